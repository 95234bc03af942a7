// make-conforming figures: the paper's case (a block refined three levels deep in the
// middle of a 16³ grid, as HexBox's own run of about 10.5K → 16.6K hexes), the same block
// in a 64³ grid, the scaling with the size of the refined region on a fixed 1M-hex mesh
// (which must not depend on the untouched mesh: the same regions on a 32³ grid for
// comparison), and an extreme case of about 8M hexes with a level difference of 4.
// Only the make-conforming step is timed; the refinements that prepare it are set-up.

#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>

#include "conform/conform_operators.hpp"
#include "harness.hpp"
#include "hexforge/kernel/document.hpp"
#include "hexforge/kernel/grid.hpp"
#include "refine/refine_operators.hpp"

namespace hexforge::bench {
namespace {

using namespace hexforge::kernel;

const operators::Refine3 kRefine3;
const operators::MakeConforming kMakeConforming;

// Live hexes whose centroid lies in the open box centre ± half.
Selection hexesNear(const Mesh& m, const Vec3& centre, const Vec3& half) {
  Selection s;
  for (HexId h = 0; h < m.hexCount(); ++h) {
    if (!m.isLive(h)) continue;
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : m.cornerPositions(h)) c += p / 8.0;
    if (((c - centre).cwiseAbs().array() < half.array()).all()) s.hexes.push_back(h);
  }
  return s;
}

// An n³ grid with nested refinements around `centre`: each half-width refines the live
// hexes inside that box, in order.
std::unique_ptr<Document> refinedGrid(int n, const std::vector<Vec3>& levels, const Vec3& centre) {
  auto doc = std::make_unique<Document>(makeGrid(n, n, n), "grid", 0);
  for (const Vec3& half : levels) doc->apply(kRefine3, {}, hexesNear(doc->mesh(), centre, half));
  return doc;
}
std::unique_ptr<Document> refinedGrid(int n, const std::vector<double>& levels) {
  std::vector<Vec3> boxes;
  for (double h : levels) boxes.push_back(Vec3::Constant(h));
  return refinedGrid(n, boxes, Vec3::Constant(n / 2.0));
}

// Times make-conforming on fresh copies of one prepared state; reports hexes before and
// after as extra lines.
void timeConforming(const Context& ctx, const std::string& name, const std::function<std::unique_ptr<Document>()>& make,
                    int runs, std::vector<Result>& out) {
  std::unique_ptr<Document> doc;
  std::size_t before = 0, after = 0;
  std::string label;
  Result r{name, 0, "ms", {}};
  r.samples = timeRuns(
      runs,
      [&] {
        doc.reset();
        doc = make();
        before = doc->mesh().liveHexCount();
      },
      [&] { label = doc->apply(kMakeConforming, {}, {}).label; });
  after = doc->mesh().liveHexCount();
  std::fprintf(stderr, "%s: %s\n", name.c_str(), label.c_str());  // what the pass did, for people
  r.size = before;
  out.push_back(r);
  out.push_back({name + ".hexes_after", before, "hexes", {double(after)}});
  (void)ctx;
}

// The paper's block: 2³ hexes at the centre refined (level 1), all their children again
// (level 2), and the 2³ grandchildren at the very centre once more (level 3). The
// half-widths keep every centroid well away from the selection boundary.
const std::vector<double> kPaperBlock = {1.0, 1.0, 0.12};

Register paperCase("conform.paper_case", [](const Context& ctx) {
  std::vector<Result> out;
  timeConforming(ctx, "conform.paper_case", [] { return refinedGrid(16, kPaperBlock); }, ctx.quick ? 2 : 15, out);
  if (!ctx.quick)
    timeConforming(ctx, "conform.paper_case.grid64", [] { return refinedGrid(64, kPaperBlock); }, 5, out);
  return out;
});

Register scaling("conform.scaling", [](const Context& ctx) {
  // A k³ block refined once in the middle; on 100³ (1M hexes) and 32³ (32K).
  std::vector<Result> out;
  const std::vector<int> blocks = ctx.quick ? std::vector<int>{1, 2} : std::vector<int>{1, 2, 4, 8, 16};
  for (int n : ctx.quick ? std::vector<int>{16} : std::vector<int>{32, 100})
    for (int k : blocks) {
      auto make = [=] {
        // Block edge k centred on the grid's centre, snapped to whole cells.
        auto doc = std::make_unique<Document>(makeGrid(n, n, n), "grid", 0);
        const Vec3 centre = Vec3::Constant(n / 2.0 + (k % 2 ? 0.5 : 0.0));
        doc->apply(kRefine3, {}, hexesNear(doc->mesh(), centre, Vec3::Constant(k / 2.0)));
        return doc;
      };
      timeConforming(ctx, "conform.scaling.block" + std::to_string(k) + ".grid" + std::to_string(n), make,
                     ctx.quick ? 2 : 5, out);
    }
  return out;
});

Register extreme("conform.extreme", [](const Context& ctx) {
  // Level difference 4: a 2×2×3 block of a 24³ grid refined four times over (all
  // descendants each time: 6.4M hexes), conformed to about 7M. Quick: a 2³ block, three
  // levels, on 8³.
  std::vector<Result> out;
  const int n = ctx.quick ? 8 : 24;
  const Vec3 half = ctx.quick ? Vec3(1, 1, 1) : Vec3(1, 1, 1.5);
  const Vec3 centre = ctx.quick ? Vec3(4, 4, 4) : Vec3(12, 12, 12.5);
  const std::vector<Vec3> levels(ctx.quick ? 3 : 4, half);
  timeConforming(ctx, "conform.extreme", [&] { return refinedGrid(n, levels, centre); }, 1, out);
  return out;
});

}  // namespace
}  // namespace hexforge::bench
