// Run by out_of_tree_plugin_test.sh: loads plugins from the default search path (the
// script points HEXFORGE_PLUGIN_PATH at the out-of-tree build of plugins/examples/twist)
// and checks that acme.twist twists, labels its event and is refused when it would
// invert an element. Exit status 0 on success; each failure is one line on stderr.

#include <cmath>
#include <iostream>
#include <string>

#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "hexforge/plugins/host.hpp"

using namespace hexforge;
using kernel::Vec3;

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  if (!ok) {
    std::cerr << "twist_smoke: " << what << "\n";
    ++failures;
  }
}

bool near(const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-12; }

std::string str(const Vec3& v) {
  return "(" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) + ")";
}

}  // namespace

int main() {
  kernel::Registry registry;
  plugins::PluginHost host(registry);
  host.loadDefault();
  for (const auto& s : host.skipped()) std::cerr << "skipped " << s.path.string() << ": " << s.reason << "\n";
  const kernel::Operator* twist = registry.find("acme.twist");
  if (!twist) {
    std::cerr << "twist_smoke: acme.twist not found on the plugin search path\n";
    return 1;
  }
  const std::string plugin = registry.pluginOf(*twist);
  check(plugin == "acme@1.0.0", "acme.twist comes from " + plugin + ", expected acme@1.0.0");

  // A 1×1×2 column: bottom layer stays, middle turns 45°, top 90° about (0.5, 0.5).
  kernel::Document doc(kernel::makeGrid(1, 1, 2));
  const auto r = doc.apply(*twist, {{"angle", 90.0}, {"axis", std::string("z")}}, {}, {.plugin = plugin});
  check(r.event != kernel::kNone, "twist made no event");
  check(r.label == "Twist 12 vertices by 90°", "label is '" + r.label + "'");
  const double h = 0.5 * std::sqrt(2.0);
  const Vec3 bottom = doc.mesh().position(0), middle = doc.mesh().position(4), top = doc.mesh().position(8);
  check(near(bottom, Vec3(0, 0, 0)), "vertex 0 moved to " + str(bottom));
  check(near(middle, Vec3(0.5, 0.5 - h, 1)), "vertex 4 is at " + str(middle) + ", expected (0.5, -0.207107, 1)");
  check(near(top, Vec3(1, 0, 2)), "vertex 8 is at " + str(top) + ", expected (1, 0, 2)");

  // Two opposite corners of a cube: the top one turns onto the position of vertex 4,
  // flattening the hex. The kernel refuses; nothing changes.
  kernel::Document cube = kernel::Document::withUnitCube();
  const kernel::Mesh before = cube.mesh();
  try {
    cube.apply(*twist, {{"angle", 180.0}}, kernel::Selection{.vertices = {0, 6}}, {.plugin = plugin});
    check(false, "a twist that inverts the cube was accepted");
  } catch (const kernel::KernelError& e) {
    std::cout << "refused as expected: " << e.what() << "\n";
  }
  check(cube.mesh() == before && cube.history().size() == 1, "the refused twist changed the document");

  if (failures == 0) std::cout << "acme.twist from " << plugin << " works: vertex 8 now at " << str(top) << "\n";
  return failures == 0 ? 0 : 1;
}
