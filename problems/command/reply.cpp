#include "reply.hpp"

#include <limits>

#include <nlohmann/json.hpp>

#include "../../core/errors.hpp"
#include "../../core/json_input.hpp"
#include "../../core/json_reader.hpp"

namespace optbench::command {

void read_reply(const std::string& line, std::int64_t id, Eigen::Index count,
                Eigen::Ref<Eigen::VectorXd> values) {
  using nlohmann::json;
  const std::string field = "command reply";
  const json parsed = parse_json_text(field, line);  // limits, duplicates, escaped quotes
  if (!parsed.is_object() || !parsed.contains("id") || !parsed.contains("f"))
    throw ConfigError(field + " lacks \"id\" or \"f\": '" + shorten_for_message(line) + "'");
  const JsonReader reply(parsed, "", field);  // paths "command reply.f[2]"
  const JsonReader got_id = reply.at("id");
  if (!got_id.value().is_number_integer() || got_id.value().get<std::int64_t>() != id)
    got_id.fail(" = " + got_id.shown() + " for request " + std::to_string(id));
  const JsonReader f = reply.at("f");
  if (!f.value().is_array() || static_cast<Eigen::Index>(f.value().size()) != count)
    f.fail(" has " +
           (f.value().is_array() ? std::to_string(f.value().size()) + " values"
                                 : "'" + f.shown() + "'") +
           " for " + std::to_string(count) + " candidates");
  for (Eigen::Index i = 0; i < count; ++i) {
    const JsonReader v = f[static_cast<std::size_t>(i)];
    if (v.value().is_null())
      values(i) = std::numeric_limits<double>::quiet_NaN();
    else if (v.value().is_number())
      values(i) = v.value().get<double>();
    else
      v.fail(" = " + v.shown() + " is neither a number nor null");
  }
}

}  // namespace optbench::command
