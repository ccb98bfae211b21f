#include "ask_tell.hpp"

#include <limits>
#include <utility>

#include "errors.hpp"
#include "observer.hpp"

namespace optbench {

// State shared by the caller and the worker, under one mutex. The phases of
// a batch: the worker sets `pending` (has_batch), the caller asks, tells
// (has_values), the worker takes the values and clears both.
struct AskTell::Shared {
  std::mutex mutex;
  std::condition_variable changed;
  Population batch;
  Eigen::VectorXd values;
  bool has_batch = false;
  bool has_values = false;
  bool finished = false;   // the optimiser returned (or threw)
  bool cancelled = false;  // the caller went away
  RunResult result;
  std::exception_ptr error;
  Population empty;
};

namespace {

// The problem the worker's evaluator sees: every batch goes to the caller.
class HandoffProblem final : public Problem {
 public:
  HandoffProblem(AskTell::Shared& shared, Bounds bounds, std::string name)
      : shared_(shared), bounds_(std::move(bounds)), name_(std::move(name)) {}
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] Bounds bounds() const override { return bounds_; }
  [[nodiscard]] double evaluate(const VectorRef& x) const override {
    Population one = x;
    Eigen::VectorXd value(1);
    evaluate_batch(one, 0, 1, value);
    return value(0);
  }
  void evaluate_batch(const Population& xs, Eigen::Index first, Eigen::Index count,
                      Eigen::Ref<Eigen::VectorXd> values) const override {
    std::unique_lock lock(shared_.mutex);
    if (shared_.cancelled) {
      values.segment(first, count).setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    shared_.batch = xs.middleCols(first, count);
    shared_.has_batch = true;
    shared_.has_values = false;
    shared_.changed.notify_all();
    shared_.changed.wait(lock, [&] { return shared_.has_values || shared_.cancelled; });
    if (shared_.has_values)
      values.segment(first, count) = shared_.values;
    else
      values.segment(first, count).setConstant(std::numeric_limits<double>::quiet_NaN());
    shared_.has_batch = false;
    shared_.has_values = false;
  }

 private:
  AskTell::Shared& shared_;
  Bounds bounds_;
  std::string name_;
};

// Stops the run once the caller has gone.
class CancelObserver final : public Observer {
 public:
  explicit CancelObserver(AskTell::Shared& shared) : shared_(shared) {}
  [[nodiscard]] bool wants_stop() const override {
    std::lock_guard lock(shared_.mutex);
    return shared_.cancelled;
  }

 private:
  AskTell::Shared& shared_;
};

}  // namespace

AskTell::AskTell(const Optimizer& optimizer, Bounds bounds, Termination termination,
                 std::uint64_t seed, std::string name)
    : shared_(std::make_shared<Shared>()) {
  if (bounds.lower.size() != bounds.upper.size() || bounds.lower.size() == 0)
    throw ConfigError("ask-tell: bounds must be non-empty and of equal size (lower " +
                      std::to_string(bounds.lower.size()) + ", upper " +
                      std::to_string(bounds.upper.size()) + ")");
  if (termination.max_evaluations <= 0)
    throw ConfigError("ask-tell: max_evaluations must be positive, got " +
                      std::to_string(termination.max_evaluations));
  worker_ = std::thread([shared = shared_, &optimizer, bounds = std::move(bounds), termination,
                         seed, name = std::move(name)]() mutable {
    RunResult result;
    std::exception_ptr error;
    try {
      const HandoffProblem problem(*shared, std::move(bounds), std::move(name));
      CancelObserver cancel(*shared);
      Observer* observers[] = {&cancel};
      EvaluatorOptions options;
      options.parallel = false;  // one batch, one ask, in the optimiser's order
      result = optimize(optimizer, problem, termination, seed, observers, options);
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard lock(shared->mutex);
    shared->result = std::move(result);
    shared->error = error;
    shared->finished = true;
    shared->has_batch = false;
    shared->changed.notify_all();
  });
}

AskTell::~AskTell() {
  {
    std::lock_guard lock(shared_->mutex);
    shared_->cancelled = true;
  }
  shared_->changed.notify_all();
  if (worker_.joinable()) worker_.join();
}

const Population& AskTell::ask() {
  std::unique_lock lock(shared_->mutex);
  shared_->changed.wait(lock, [&] { return shared_->has_batch || shared_->finished; });
  if (shared_->finished) return shared_->empty;
  return shared_->batch;
}

void AskTell::tell(const Eigen::VectorXd& values) {
  {
    std::lock_guard lock(shared_->mutex);
    if (!shared_->has_batch || shared_->has_values)
      throw ConfigError("ask-tell: tell() without a pending ask()");
    if (values.size() != shared_->batch.cols())
      throw ConfigError("ask-tell: told " + std::to_string(values.size()) + " values for " +
                        std::to_string(shared_->batch.cols()) + " candidates");
    shared_->values = values;
    shared_->has_values = true;
  }
  shared_->changed.notify_all();
  // Wait until the worker has taken the values and either asks again or ends,
  // so that done() right after tell() is accurate.
  std::unique_lock lock(shared_->mutex);
  shared_->changed.wait(
      lock, [&] { return shared_->finished || (shared_->has_batch && !shared_->has_values); });
}

bool AskTell::done() {
  std::unique_lock lock(shared_->mutex);
  shared_->changed.wait(lock, [&] { return shared_->has_batch || shared_->finished; });
  return shared_->finished;
}

RunResult AskTell::result() {
  std::unique_lock lock(shared_->mutex);
  shared_->changed.wait(lock, [&] { return shared_->finished; });
  if (shared_->error) std::rethrow_exception(shared_->error);
  return shared_->result;
}

}  // namespace optbench
