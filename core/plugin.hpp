#pragma once
// The plugin contract: a shared library that adds optimisers and problems to
// a running optbench without rebuilding it (`optbench --plugin libmine.so ...`,
// or a suite file's "plugins" list).
//
// A plugin defines exactly one entry point with OPTBENCH_PLUGIN:
//
//   #include <optbench/core/plugin.hpp>
//   OPTBENCH_PLUGIN("mine", host) {
//     host.add_optimizer(my_optimizer_entry());  // optimizer_entry(...), core/optimizer.hpp
//     host.add_problem(my_problem_entry());
//   }
//
// which exports the C function `optbench_plugin_v1` returning a description:
// the ABI tag it was compiled with (kPluginAbi and the C++ standard library's
// ABI), its name, and its registration function. The loader
// (harness/plugin.hpp) refuses a plugin whose ABI tag differs from its own
// with an error naming both. The registrations go through the host's
// PluginHost, so the plugin adds to the host's registries even though it
// carries its own copy of the optbench code it links.
#include <cstdint>

#include "optimizer.hpp"
#include "problem.hpp"
#include "registry.hpp"
#include "report_section.hpp"

namespace optbench {

// Bumped whenever a change to the contracts (Problem, Optimizer, Evaluator,
// RegistryEntry, Parameters) changes their layout or virtual functions.
inline constexpr std::uint32_t kPluginAbi = 2;

// What the host offers a plugin while it registers.
class PluginHost {
 public:
  virtual void add_optimizer(RegistryEntry<Optimizer> entry) = 0;
  virtual void add_problem(RegistryEntry<Problem> entry) = 0;
  // A section of `optbench report` for the plugin's problems
  // (core/report_section.hpp); its name must not be taken.
  virtual void add_report_section(ReportSection section) = 0;

 protected:
  ~PluginHost() = default;
};

// The ABI of the translation unit that includes this header: optbench's
// plugin ABI, the standard library's dual-ABI switch and the sizes of the
// types that cross the boundary.
struct PluginAbiTag {
  std::uint32_t optbench_abi;
  std::uint32_t cxx11_abi;
  std::uint32_t registry_entry_size;
  std::uint32_t evaluator_size;
  std::uint32_t parameters_size;
  // Eigen's alignment of heap and fixed-size objects, which follows the
  // instruction set: a plugin built for another one would free the host's
  // vectors with the wrong deallocator.
  std::uint32_t eigen_max_align_bytes;
  friend bool operator==(const PluginAbiTag&, const PluginAbiTag&) = default;
};

inline constexpr PluginAbiTag current_plugin_abi() {
  return {
    kPluginAbi,
#if defined(_GLIBCXX_USE_CXX11_ABI)
        static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI),
#else
        0u,
#endif
        static_cast<std::uint32_t>(sizeof(RegistryEntry<Optimizer>)),
        static_cast<std::uint32_t>(sizeof(Evaluator)),
        static_cast<std::uint32_t>(sizeof(Parameters)),
        static_cast<std::uint32_t>(EIGEN_MAX_ALIGN_BYTES)
  };
}

struct PluginDescription {
  PluginAbiTag abi;
  const char* name;
  void (*register_entries)(PluginHost& host);
};

}  // namespace optbench

// The symbol the loader looks up.
#define OPTBENCH_PLUGIN_ENTRY_SYMBOL "optbench_plugin_v1"

#define OPTBENCH_PLUGIN(plugin_name, host_variable)                                      \
  static void optbench_plugin_register(::optbench::PluginHost& host_variable);           \
  extern "C" __attribute__((visibility("default"))) const ::optbench::PluginDescription* \
  optbench_plugin_v1() {                                                                 \
    static const ::optbench::PluginDescription description{                              \
        ::optbench::current_plugin_abi(), plugin_name, &optbench_plugin_register};       \
    return &description;                                                                 \
  }                                                                                      \
  static void optbench_plugin_register(::optbench::PluginHost& host_variable)
