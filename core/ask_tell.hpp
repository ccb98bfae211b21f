#pragma once
// Ask/tell: any optimiser driven from outside, for loops optbench does not
// own (a test rig that measures candidates when it can, a user's own
// scheduler, another language through bindings):
//
//   AskTell run(optimizer, bounds, {.max_evaluations = 200}, seed);
//   while (!run.done()) {
//     const Population& xs = run.ask();           // one candidate per column
//     run.tell(measure_each_column(xs));          // values in the same order
//   }
//   RunResult r = run.result();
//
// Design: the optimiser's own `run` executes unchanged on a worker thread,
// against an Evaluator whose problem hands each batch over to the caller and
// blocks until the values are told. The evaluator runs serially (no
// parallel chunks), so every batch the optimiser asks for arrives as one ask
// in the optimiser's order, and budget, best-so-far, failure penalties
// (non-finite told values count as failures) and termination behave exactly
// as in optbench's own loop. The worker only ever waits for the caller, so
// the sequence of asks is a function of the seed and the told values alone:
// the same seed and values give bit-identical candidates and result.
// The very first evaluation is asked alone (the evaluator times one
// candidate before it splits batches); later asks are whole generations.
//
// One AskTell is used from one thread at a time. Destroying it before done()
// stops the optimiser (its remaining evaluations get NaN and an observer
// stops the run) and joins the worker.
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "optimizer.hpp"
#include "problem.hpp"
#include "termination.hpp"

namespace optbench {

class AskTell {
 public:
  // The optimiser must outlive this object. `name` is what the handed-over
  // problem reports (e.g. in messages).
  AskTell(const Optimizer& optimizer, Bounds bounds, Termination termination, std::uint64_t seed,
          std::string name = "ask-tell");
  ~AskTell();
  AskTell(const AskTell&) = delete;
  AskTell& operator=(const AskTell&) = delete;

  // The next candidates to evaluate (columns; within the bounds). Blocks
  // until the optimiser has produced them; 0 columns once done(). Calling
  // ask() again before tell() returns the same batch.
  const Population& ask();
  // Values for the columns of the last ask(), in order. ConfigError if no
  // batch is pending or the count differs.
  void tell(const Eigen::VectorXd& values);
  // True once the optimiser has returned (budget, target or iteration limit).
  [[nodiscard]] bool done();
  // The run's record (as optimize() returns it); waits until done(). Rethrows
  // an exception the optimiser raised.
  RunResult result();

  struct Shared;  // the handoff state (ask_tell.cpp)

 private:
  std::shared_ptr<Shared> shared_;
  std::thread worker_;
};

}  // namespace optbench
