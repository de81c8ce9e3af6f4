// SPDX-License-Identifier: Apache-2.0
// A misbehaving plugin gets clear errors and warnings, and the host goes on.
#include "test_support.h"

namespace celfx::host::test {
namespace {

std::string all_text(const std::vector<Message>& msgs, bool host_only) {
  std::string s;
  for (const auto& m : msgs)
    if (!host_only || m.from_host) s += m.text + "\n";
  return s;
}

std::unique_ptr<Instance> misbehaving(int behaviour) {
  auto inst = make_instance(kMisbehaving);
  EXPECT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 16, 16), 4))));
  EXPECT_TRUE(inst->set_value("behaviour", behaviour));
  return inst;
}

void good_plugin_still_renders() {
  auto inst = make_instance(kCInvert);
  auto src = pattern(Roi(0, 0, 16, 16), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
  celfx::Image out(Roi(0, 0, 16, 16), 4);
  auto r = inst->render(0, 1.0, out.bounds(), out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_NEAR(out.pixel(3, 4)[0], 1.0f - src->pixel(3, 4)[0], 1e-6);
}

TEST(Misbehaving, BadPropertiesInDescribeAreReportedNotFatal) {
  Plugin& p = plugin(kMisbehaving);
  ASSERT_TRUE(p.describe());
  const std::string warnings = all_text(p.messages(), true);
  EXPECT_TRUE(contains(warnings, "unknown property 'OfxImageEffectPropSupportsTile'")) << warnings;
  EXPECT_TRUE(contains(warnings, "kOfxStatErrUnknown")) << warnings;
  EXPECT_TRUE(contains(warnings, "'OfxImageEffectPropSupportsMultiResolution'")) << warnings;
  EXPECT_TRUE(contains(warnings, "as string, but it is a int property")) << warnings;
  EXPECT_TRUE(contains(warnings, "'OfxParamPropDefault'")) << warnings;
  // The bad set did not change the real property.
  EXPECT_TRUE(p.describe().value()->supports_multi_resolution);
}

TEST(Misbehaving, AFailedRenderSaysWhoWhatAndWhy) {
  auto inst = misbehaving(0);
  celfx::Image out(Roi(0, 0, 16, 16), 4);
  auto r = inst->render(2, 1.0, out.bounds(), out.view());
  ASSERT_FALSE(r);
  const std::string& m = r.status().message();
  EXPECT_TRUE(contains(m, kMisbehaving)) << m;
  EXPECT_TRUE(contains(m, "OfxImageEffectActionRender")) << m;
  EXPECT_TRUE(contains(m, "kOfxStatFailed")) << m;
  EXPECT_TRUE(contains(m, "render refused: this plugin always fails (code 42)")) << m;
  const auto msgs = inst->messages();
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs.back().id, "misbehaving.fail");
  good_plugin_still_renders();
}

TEST(Misbehaving, ARenderThatWritesNothingIsCaught) {
  auto inst = misbehaving(1);
  inst->set_check_output(true);
  celfx::Image out(Roi(0, 0, 16, 16), 4);
  auto r = inst->render(0, 1.0, out.bounds(), out.view());
  ASSERT_TRUE(r) << r.status().message();  // the plugin said OK...
  const std::string warnings = all_text(inst->messages(), true);
  EXPECT_TRUE(contains(warnings, "left 256 of 256 pixels of the window unwritten")) << warnings;
  EXPECT_TRUE(std::isnan(out.pixel(0, 0)[0]));  // ...and the unwritten pixels show
  good_plugin_still_renders();
}

TEST(Misbehaving, LeakedImagesAreFreedWithAWarning) {
  auto inst = misbehaving(2);
  celfx::Image out(Roi(0, 0, 16, 16), 4);
  auto r = inst->render(0, 1.0, out.bounds(), out.view());
  ASSERT_TRUE(r) << r.status().message();
  const std::string warnings = all_text(inst->messages(), true);
  EXPECT_TRUE(contains(warnings, "did not release 1 image(s) fetched during OfxImageEffectActionRender")) << warnings;
  good_plugin_still_renders();
}

TEST(Misbehaving, ANonFiniteRegionOfDefinitionFails) {
  auto inst = misbehaving(3);
  auto rod = inst->region_of_definition(0, 1.0);
  ASSERT_FALSE(rod);
  EXPECT_TRUE(contains(rod.status().message(), "OfxImageEffectActionGetRegionOfDefinition")) << rod.status().message();
  EXPECT_TRUE(contains(rod.status().message(), "not 4 finite numbers")) << rod.status().message();
  celfx::Image out(Roi(0, 0, 16, 16), 4);
  EXPECT_FALSE(inst->render(0, 1.0, out.bounds(), out.view()));
  good_plugin_still_renders();
}

TEST(Misbehaving, ARenderNotHandledFails) {
  auto inst = misbehaving(4);
  celfx::Image out(Roi(0, 0, 16, 16), 4);
  auto r = inst->render(0, 1.0, out.bounds(), out.view());
  ASSERT_FALSE(r);
  EXPECT_TRUE(contains(r.status().message(), "did not handle the render action")) << r.status().message();
  EXPECT_EQ(r.ofx_status(), 14);  // kOfxStatReplyDefault
  good_plugin_still_renders();
}

}  // namespace
}  // namespace celfx::host::test
