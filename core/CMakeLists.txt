# Layer 1: the contracts. Depends on Eigen, oneTBB (evaluator only) and
# nlohmann_json (parameters only, forward-declared in headers).
add_library(optbench_core STATIC problem.cpp parameters.cpp evaluator.cpp optimizer.cpp)
target_include_directories(optbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(optbench_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE TBB::tbb optbench_warnings)
target_link_libraries(optbench_core INTERFACE TBB::tbb)
