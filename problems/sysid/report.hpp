#pragma once
// The JSON reports of `optbench sysid generate|identify|validate` (what each
// prints and generate writes to generator.json), built from the results of
// generator.hpp and identification.hpp so that every front-end reports the
// same fields. The front-end adds what only it knows (its arguments, output
// paths, the build); nlohmann::json objects keep their keys sorted, so the
// order in which parts are added does not change the text. Format:
// problems/sysid/README.md.
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../helicopter/model.hpp"
#include "generator.hpp"
#include "identification.hpp"

namespace optbench::sysid {

// "record-NN.csv": the name of the generator's record `index` (0-based).
std::string record_file_name(std::size_t index);

// generate: the record files, the true model's file, the options and the
// noise levels at noise = 1 per measured channel.
nlohmann::json generate_report(const std::vector<std::string>& record_files,
                               const std::string& true_model_file, const GeneratorOptions& options);

// The parameters that none of `stages` identifies (space-separated, in
// heli::parameter_names order; empty when all are).
std::string parameters_not_identified(const std::vector<SubModel>& stages);
// The identified model's notes: where its parameters come from.
std::string identified_model_notes(const std::string& not_identified,
                                   const std::string& prior_name);

// identify: per stage, the search and Levenberg-Marquardt costs and each
// parameter's search value, refined value and standard error (null if not finite).
nlohmann::json stages_report(const std::vector<StageReport>& stages);

// validate: per record the fit in % of every channel, and their means over
// the records (null where not finite), with the fit's definition.
nlohmann::json validation_report(const std::vector<RecordValidation>& results);
// The first record's figure trace as CSV (time, measured and model phi,
// theta, r), headed by a comment naming the record and `model_file`.
std::string validation_trace_csv(const RecordValidation& first, const std::string& model_file);

// Relative error of every identified parameter against a known truth, and
// the largest one.
nlohmann::json parameter_errors(const heli::Model& identified, const heli::Model& truth);

}  // namespace optbench::sysid
