#pragma once
// One reply line of optbench-command/1 ({"id":k,"f":[f_1, ...]}) checked and
// read. The line comes from the least trusted input there is (a user's
// program), so it is read within the JSON limits of every other outside input
// (core/json_input.hpp: nesting depth, size, duplicate keys refused) and every
// message quotes it escaped (shorten_for_message), so a hostile reply is a
// ConfigError, never a stack overflow, a "last key wins" or a message that
// cannot be stored as JSON.
#include <cstdint>
#include <string>

#include "../../core/types.hpp"

namespace optbench::command {

// values(i) = f_i (null: NaN, the program says the candidate failed) for a
// reply to request `id` with `count` candidates; ConfigError "command reply:
// ..." naming what is wrong otherwise (not JSON, too deep or large, a repeated
// key, no "id"/"f", another id, another count, a value neither number nor null).
void read_reply(const std::string& line, std::int64_t id, Eigen::Index count,
                Eigen::Ref<Eigen::VectorXd> values);

}  // namespace optbench::command
