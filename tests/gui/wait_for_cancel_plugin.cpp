// A GUI-test plugin whose one operator moves a vertex, then waits until it is cancelled:
// a worker job that is still running when the test cancels it, whatever the machine's
// speed (the cancel test waits on that, not on a race with a real operator).
#include <chrono>
#include <memory>
#include <thread>

#include "hexforge/kernel/errors.hpp"
#include "hexforge/kernel/plugin.hpp"

namespace {

using namespace hexforge::kernel;

class WaitForCancel : public Operator {
 public:
  const OperatorDeclaration& declaration() const override {
    static const OperatorDeclaration d{
        .id = "guitest.wait-for-cancel",
        .label = "Wait for cancel",
        .description = "Moves vertex 0 and waits until cancelled (a test fixture).",
    };
    return d;
  }
  OperatorResult run(const OperatorInput& input, Transaction& tx) const override {
    tx.moveVertex(0, tx.mesh().position(0) + Vec3(0.01, 0, 0));
    input.progress.report(0.5, "waiting to be cancelled");
    const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (!input.progress.cancelled()) {
      if (std::chrono::steady_clock::now() > until) throw KernelError("guitest.wait-for-cancel was never cancelled");
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    input.progress.checkpoint();  // throws Cancelled
    return {};
  }
  // Big enough that the window runs it on the worker.
  std::optional<WorkEstimate> estimate(const OperatorInput&, const Mesh& mesh) const override {
    return WorkEstimate{.newHexes = 1'000'000, .newVertices = 0, .liveHexesAfter = mesh.liveHexCount()};
  }
};

void registerOperators(Registry& r) { r.addOperator(std::make_unique<WaitForCancel>()); }

}  // namespace

HEXFORGE_PLUGIN("gui-test-wait", "1.0.0", registerOperators)
