// SPDX-License-Identifier: Apache-2.0
// The host's multi-plane extension (plane suite V2, GetClipComponents, plane
// strings) against CPlanes, a plain-C plugin that uses the suite directly.
#include "tests/ofx/host/test_support.h"

namespace celfx::host::test {
namespace {

constexpr const char* kCPlanes = "org.celfx.test.CPlanes";

Plugin& cplanes() {
  static PluginCache* c = [] {
    auto* pc = new PluginCache;
    pc->add_bundle(bundle("CPlanes"));
    return pc;
  }();
  Plugin* p = c->find(kCPlanes);
  if (!p) throw std::runtime_error("CPlanes not loaded");
  return *p;
}

std::shared_ptr<const Image> filled(const Roi& r, int nc, float base) {
  auto im = std::make_shared<Image>(r, nc);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      for (int c = 0; c < nc; ++c) im->pixel(x, y)[c] = base + 0.001f * float(x + 100 * y) + 0.1f * float(c);
  return im;
}

// A Source with a colour image and, when `with_lines`, a 1-channel "Lines" plane.
ClipSource source(const Roi& r, bool with_lines) {
  auto colour = filled(r, 4, 0.2f);
  auto lines = filled(r, 1, 0.7f);
  ClipSource s = ClipSource::still(colour, 0, 10);
  if (with_lines) s.planes = {{"Lines", {"Y"}}};
  s.fetch = [colour, lines, with_lines](double) -> std::optional<Frame> {
    Frame f{colour, true, 1.0, {}};
    if (with_lines) f.planes.push_back({{"Lines", {"Y"}}, lines});
    return f;
  };
  return s;
}

TEST(Planes, ThePluginIsMultiPlanarAndDeclaresItsPlanes) {
  auto fx = std::move(cplanes().create_instance().value());
  EXPECT_TRUE(fx->descriptor().multi_planar);
  ASSERT_TRUE(fx->connect("Source", source(Roi(0, 0, 8, 6), true)).is_ok());
  auto comps = fx->clip_components(0);
  ASSERT_TRUE(comps.ok()) << comps.status().message();
  const auto& out = comps.value().at("Output");
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[1].name, "half");
  EXPECT_EQ(out[2].name, "lines");
  EXPECT_EQ(out[3].channels, (std::vector<std::string>{"X", "Y"}));
  const auto& in = comps.value().at("Source");
  ASSERT_EQ(in.size(), 2u);
  EXPECT_EQ(in[1].name, "Lines");
}

TEST(Planes, OneRenderActionFillsEveryPlaneAndUndeclaredPlanesAreRefused) {
  const Roi r(0, 0, 8, 6);
  for (bool strict : {false, true}) {
    auto fx = std::move(cplanes().create_instance().value());
    fx->set_strict(strict);
    ASSERT_TRUE(fx->connect("Source", source(r, true)).is_ok());
    Image colour(r, 4), half(r, 4), lines(r, 1), count(r, 2);
    ActionResult res = fx->render_planes(
        0, 1.0, r, {{"", colour.view()}, {"half", half.view()}, {"lines", lines.view()}, {"count", count.view()}});
    ASSERT_TRUE(res.ok()) << res.status().message();
    const auto src = filled(r, 4, 0.2f);
    const auto lsrc = filled(r, 1, 0.7f);
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 8; ++x) {
        for (int c = 0; c < 4; ++c) {
          EXPECT_FLOAT_EQ(colour.pixel(x, y)[c], src->pixel(x, y)[c]);
          EXPECT_FLOAT_EQ(half.pixel(x, y)[c], src->pixel(x, y)[c] * 0.5f);
        }
        EXPECT_FLOAT_EQ(lines.pixel(x, y)[0], lsrc->pixel(x, y)[0]);
        EXPECT_FLOAT_EQ(count.pixel(x, y)[1], 11.0f);  // kOfxStatErrValue: "Secret" was not declared
      }
    // Every plane from one render action (per tile in strict mode).
    EXPECT_EQ(fx->render_count(), strict ? uint64_t(count.pixel(0, 5)[0]) : 1u);
    if (!strict) {
      EXPECT_FLOAT_EQ(count.pixel(0, 0)[0], 1.0f);
    }
    bool warned = false;
    for (const Message& m : fx->messages())
      warned = warned || (m.from_host && m.text.find("Secret") != std::string::npos &&
                          m.text.find("did not declare") != std::string::npos);
    EXPECT_TRUE(warned) << "the host names the undeclared plane";
  }
}

TEST(Planes, AMissingPlaneIsNoImageAndAnUnknownOutputPlaneFails) {
  const Roi r(0, 0, 8, 6);
  auto fx = std::move(cplanes().create_instance().value());
  ASSERT_TRUE(fx->connect("Source", source(r, false)).is_ok());
  Image lines(r, 1);
  ASSERT_TRUE(fx->render_planes(0, 1.0, r, {{"lines", lines.view()}}).ok());
  EXPECT_FLOAT_EQ(lines.pixel(2, 2)[0], 0.0f);  // no Lines on Source: the plugin's default
  Image other(r, 4);
  ActionResult res = fx->render_planes(0, 1.0, r, {{"shadow", other.view()}});
  EXPECT_FALSE(res.ok());
  EXPECT_NE(res.status().message().find("'shadow'"), std::string::npos);
}

TEST(Planes, WithoutTheSuiteThereAreNoPlanes) {
  auto fx = std::move(cplanes().create_instance().value());
  fx->set_multiplane(false);
  EXPECT_FALSE(fx->multiplane());
  Image img(Roi(0, 0, 8, 6), 4);
  EXPECT_FALSE(fx->render_planes(0, 1.0, img.bounds(), {{"half", img.view()}}).ok());
  EXPECT_FALSE(fx->clip_components(0).ok());
}

}  // namespace
}  // namespace celfx::host::test
