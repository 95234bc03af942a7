// Preview transactions: an operator run shown but not recorded. Previews replace each
// other, cancel restores the bits, confirm makes exactly the event apply() would, the
// project writes nothing until then, and nothing else may move head meanwhile.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/core_operators.hpp"
#include "geometry/geometry_operators.hpp"
#include "hexforge/kernel/journal.hpp"
#include "hexforge/storage/project.hpp"
#include "operator_test_support.hpp"
#include "topology/topology_operators.hpp"

namespace hexforge::operators::test {
namespace {

const Transform kTransform;

struct Log : DocumentObserver {
  std::vector<std::string> lines;
  void willCommit(const Change& c) override { lines.push_back(std::string("will ") + toString(c.kind)); }
  void didChange(const Change& c) override { lines.push_back(std::string("did ") + toString(c.kind)); }
};

Parameters by(double z) { return {{"by", Vec3(0, 0, z)}}; }

TEST(Preview, PreviewsReplaceEachOtherAndCancelRestoresTheBits) {
  Document doc = Document::withUnitCube();
  const Mesh original = doc.mesh();
  Log log;
  doc.subscribe(&log);
  EXPECT_EQ(doc.preview(kTransform, by(0.1), hexes({0})), "Translate 8 vertices by (0, 0, 0.1)");
  EXPECT_TRUE(doc.previewing());
  EXPECT_EQ(doc.history().size(), 1u);
  EXPECT_EQ(doc.head(), 0u);
  doc.preview(kTransform, by(0.2), hexes({0}));  // follows the mouse: not 0.3
  EXPECT_EQ(doc.mesh().position(0).z(), 0.2);
  EXPECT_EQ(doc.previewEvent()->id, 1u);  // the id it would get
  doc.cancelPreview();
  EXPECT_FALSE(doc.previewing());
  EXPECT_TRUE(doc.mesh() == original);
  // The replacement is one change: the old preview out, the new one in.
  EXPECT_EQ(log.lines, (std::vector<std::string>{"did previewed", "did previewed", "did preview-reverted"}));
  doc.cancelPreview();  // none open: nothing
  doc.unsubscribe(&log);
}

TEST(Preview, AReplacementIsOneChangeAndARefusedOneKeepsThePreviewBefore) {
  Document doc = Document::withUnitCube();
  struct Steps : DocumentObserver {
    std::vector<std::vector<bool>> changes;
    void didChange(const Change& c) override {
      std::vector<bool> forward;
      for (const auto& step : c.steps) forward.push_back(step.forward);
      changes.push_back(forward);
    }
  } steps;
  doc.subscribe(&steps);
  doc.preview(kTransform, by(0.1), hexes({0}));
  doc.preview(kTransform, by(0.2), hexes({0}));
  ASSERT_EQ(steps.changes.size(), 2u);
  EXPECT_EQ(steps.changes[1], (std::vector<bool>{false, true}));  // 0.1 reverted, 0.2 applied
  const Mesh shown = doc.mesh();
  // Scaling by zero flattens the cube: refused, and the 0.2 preview stays as it was.
  EXPECT_THROW(doc.preview(kTransform, {{"mode", std::string("scale")}, {"factor", Vec3(1, 1, 0)}}, hexes({0})),
               KernelError);
  EXPECT_TRUE(doc.previewing());
  EXPECT_TRUE(doc.mesh() == shown);
  EXPECT_EQ(steps.changes.size(), 2u);  // observers heard nothing of the refusal
  EXPECT_EQ(doc.previewEvent()->label, "Translate 8 vertices by (0, 0, 0.2)");
  doc.cancelPreview();
  EXPECT_TRUE(doc.mesh() == Document::withUnitCube().mesh());
  doc.unsubscribe(&steps);
}

TEST(Preview, ConfirmMakesExactlyTheEventApplyWouldHaveMade) {
  Document previewed = Document::withUnitCube(), applied = Document::withUnitCube();
  previewed.preview(kTransform, by(0.3), hexes({0}));
  previewed.preview(kTransform, by(0.5), hexes({0}), {.plugin = "core-geometry@0.1.0", .timeMs = 7});
  Log log;
  previewed.subscribe(&log);
  const auto r = previewed.confirmPreview();
  previewed.unsubscribe(&log);
  applied.apply(kTransform, by(0.5), hexes({0}), {.plugin = "core-geometry@0.1.0", .timeMs = 7});
  EXPECT_EQ(r.event, 1u);
  EXPECT_EQ(r.label, "Translate 8 vertices by (0, 0, 0.5)");
  EXPECT_EQ(log.lines, (std::vector<std::string>{"did preview-reverted", "will applied", "did applied"}));
  EXPECT_TRUE(previewed.mesh() == applied.mesh());
  const Event &a = previewed.history().event(1), &b = applied.history().event(1);
  EXPECT_EQ(toJson(a.parameters), toJson(b.parameters));
  EXPECT_EQ(a.plugin, b.plugin);
  EXPECT_EQ(a.timeMs, 7);
  EXPECT_TRUE(a.delta == b.delta);
  previewed.undo();
  EXPECT_TRUE(previewed.mesh() == Document::withUnitCube().mesh());
  EXPECT_THROW(previewed.confirmPreview(), KernelError);  // none open
}

TEST(Preview, NothingElseMovesHeadWhileAPreviewIsOpenAndARefusalOpensNone) {
  Document doc = Document::withUnitCube();
  doc.apply(Extrude(), {}, faces({{0, 1}}));
  doc.preview(kTransform, by(0.1), hexes({0}));
  EXPECT_THROW(doc.undo(), KernelError);
  EXPECT_THROW(doc.apply(Extrude(), {}, faces({{1, 1}})), KernelError);
  EXPECT_THROW(doc.checkout(0), KernelError);
  doc.cancelPreview();
  const Mesh before = doc.mesh();
  std::vector<VertexId> middle;  // the face between the cube and the extruded hex
  for (VertexId v = 0; v < doc.mesh().vertexCount(); ++v)
    if (doc.mesh().position(v).z() == 1.0) middle.push_back(v);
  EXPECT_THROW(doc.preview(kTransform, by(-5), vertices(middle)), KernelError);  // inverts: refused like apply
  EXPECT_FALSE(doc.previewing());
  EXPECT_TRUE(doc.mesh() == before);
}

TEST(Preview, AConfirmedPreviewsJournalLineReplaysToTheSameMesh) {
  const Registry& registry = coreRegistry("test");
  Document doc = Document::withUnitCube();
  doc.apply(Extrude(), {}, faces({{0, 1}}));
  // A drag: three previews of a rotation, the last one confirmed.
  const Selection top = faces({{1, 1}});
  for (double angle : {5.0, 12.5, 33.3333333333333})
    doc.preview(kTransform, {{"mode", std::string("rotate")}, {"angle", angle}, {"axis", Vec3(0.3, 0.1, 1)}}, top);
  const EventId confirmed = doc.confirmPreview().event;
  const std::string line = formatEventLine(doc.history().event(confirmed), registry);
  EXPECT_NE(line.find("angle=33.3333333333333"), std::string::npos) << line;
  Document replay = Document::withUnitCube();
  replay.apply(Extrude(), {}, faces({{0, 1}}));
  const auto command = parseJournalLine(line, 1, registry);
  ASSERT_TRUE(command && command->op);
  replay.apply(*command->op, command->parameters, command->selection);
  EXPECT_TRUE(replay.mesh() == doc.mesh()) << line;  // bit for bit
}

TEST(Preview, TheProjectWritesNothingUntilConfirmed) {
  const auto path = std::filesystem::temp_directory_path() / ("hexforge-preview-" + std::to_string(::getpid()) + ".hexf");
  std::filesystem::remove(path);
  {
    Document doc = Document::withUnitCube();
    auto project = storage::Project::create(path, doc);
    doc.preview(kTransform, by(0.1), hexes({0}));
    doc.preview(kTransform, by(0.2), hexes({0}));
    EXPECT_EQ(storage::Project::readHistory(path).history.size(), 1u);
    doc.cancelPreview();
    doc.preview(kTransform, by(0.4), hexes({0}));
    doc.confirmPreview();
    project->finish();
  }
  auto opened = storage::Project::openForReading(path);
  EXPECT_EQ(opened.document->history().size(), 2u);
  EXPECT_EQ(opened.document->mesh().position(0).z(), 0.4);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace hexforge::operators::test
