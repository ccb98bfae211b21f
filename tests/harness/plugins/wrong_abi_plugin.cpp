// A test plugin that claims another plugin ABI: the loader must refuse it.
#include "../../../core/plugin.hpp"

namespace {
void register_nothing(optbench::PluginHost& /*host*/) {}
}  // namespace

extern "C" __attribute__((visibility("default"))) const optbench::PluginDescription*
optbench_plugin_v1() {
  static const optbench::PluginDescription description{[] {
                                                         optbench::PluginAbiTag tag =
                                                             optbench::current_plugin_abi();
                                                         tag.optbench_abi += 1;
                                                         return tag;
                                                       }(),
                                                       "test-wrong-abi", &register_nothing};
  return &description;
}
