#include "optbench/problems/command/reply.hpp"

#include <limits>

#include <nlohmann/json.hpp>

#include "optbench/core/errors.hpp"
#include "optbench/core/json_input.hpp"

namespace optbench::command {

void read_reply(const std::string& line, std::int64_t id, Eigen::Index count,
                Eigen::Ref<Eigen::VectorXd> values) {
  using nlohmann::json;
  const std::string field = "command reply";
  const json reply = parse_json_text(field, line);  // limits, duplicates, escaped quotes
  const auto shown = [](const json& v) { return shorten_for_message(v.dump()); };
  if (!reply.is_object() || !reply.contains("id") || !reply.contains("f"))
    throw ConfigError(field + " lacks \"id\" or \"f\": '" + shorten_for_message(line) + "'");
  const json& got_id = reply.at("id");
  if (!got_id.is_number_integer() || got_id.get<std::int64_t>() != id)
    throw ConfigError(field + " id = " + shown(got_id) + " for request " + std::to_string(id));
  const json& f = reply.at("f");
  if (!f.is_array() || static_cast<Eigen::Index>(f.size()) != count)
    throw ConfigError(field + " f has " +
                      (f.is_array() ? std::to_string(f.size()) + " values" : "'" + shown(f) + "'") +
                      " for " + std::to_string(count) + " candidates");
  for (Eigen::Index i = 0; i < count; ++i) {
    const json& v = f[static_cast<std::size_t>(i)];
    if (v.is_null())
      values(i) = std::numeric_limits<double>::quiet_NaN();
    else if (v.is_number())
      values(i) = v.get<double>();
    else
      throw ConfigError(field + " f[" + std::to_string(i) + "] = " + shown(v) +
                        " is neither a number nor null");
  }
}

}  // namespace optbench::command
