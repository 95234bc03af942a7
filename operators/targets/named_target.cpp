#include "hexforge/kernel/document_state.hpp"
#include "hexforge/kernel/errors.hpp"
#include "targets/target_operators.hpp"

namespace hexforge::operators {

using namespace kernel;

namespace {

std::string targetNames(const DocumentState& state) {
  std::string out;
  for (const Target& t : state.targets()) out += (out.empty() ? "" : ", ") + t.name;
  return out;
}

}  // namespace

const Target& namedTarget(const DocumentState& state, const std::string& name, const std::string& operatorId) {
  if (state.targets().empty())
    throw KernelError(operatorId + ": there is no target surface; add one first (target-add file=FILE)");
  if (name.empty()) {
    if (state.targets().size() == 1) return state.targets().front();
    throw KernelError(operatorId + ": there are " + std::to_string(state.targets().size()) +
                      " targets (" + targetNames(state) + "); say which with target=NAME");
  }
  if (const Target* t = state.findTarget(name)) return *t;
  throw KernelError(operatorId + ": there is no target named '" + name + "' (there is " + targetNames(state) + ")");
}

Placement placementOf(const Vec3& translate, const Vec3& rotateDegrees, double scale) {
  const double toRadians = 3.14159265358979323846 / 180.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(rotateDegrees.z() * toRadians, Vec3::UnitZ()) *
                             Eigen::AngleAxisd(rotateDegrees.y() * toRadians, Vec3::UnitY()) *
                             Eigen::AngleAxisd(rotateDegrees.x() * toRadians, Vec3::UnitX()))
                                .toRotationMatrix();
  Placement p;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) p.rows[4 * i + j] = scale * r(i, j);
    p.rows[4 * i + 3] = translate[i];
  }
  // Exact zeros where no rotation was asked: the identity stays the identity bit for bit.
  if (rotateDegrees.isZero())
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.rows[4 * i + j] = i == j ? scale : 0.0;
  return p;
}

}  // namespace hexforge::operators
