// SPDX-License-Identifier: Apache-2.0
// DescribeInContext read back: clips, parameters and effect properties as the
// C plugin declares them.
#include "ofx_support/host/internal.h"
#include "test_support.h"

namespace celfx::host::test {
namespace {

TEST(Describe, DefaultContextIsGeneral) {
  EXPECT_EQ(plugin(kCInvert).default_context(), "OfxImageEffectContextGeneral");
  EXPECT_EQ(plugin(kMisbehaving).default_context(), "OfxImageEffectContextFilter");
}

TEST(Describe, ClipsAsDeclared) {
  auto d = plugin(kCInvert).describe("OfxImageEffectContextGeneral");
  ASSERT_TRUE(d) << d.status().message();
  const EffectDescriptor& desc = *d.value();
  EXPECT_EQ(desc.context, "OfxImageEffectContextGeneral");
  ASSERT_EQ(desc.clips.size(), 3u);
  EXPECT_EQ(desc.clips[0].name, "Source");
  EXPECT_EQ(desc.clips[1].name, "Mask");
  EXPECT_EQ(desc.clips[2].name, "Output");
  EXPECT_EQ(desc.clips[0].components, (std::vector<std::string>{"OfxImageComponentRGBA", "OfxImageComponentAlpha"}));
  EXPECT_FALSE(desc.clips[0].optional);
  const ClipInfo* mask = desc.find_clip("Mask");
  ASSERT_NE(mask, nullptr);
  EXPECT_TRUE(mask->optional);
  EXPECT_TRUE(mask->is_mask);
  EXPECT_EQ(mask->label, "Mask");
  EXPECT_EQ(mask->components, std::vector<std::string>{"OfxImageComponentAlpha"});
  EXPECT_FALSE(mask->temporal);

  auto f = plugin(kCInvert).describe("OfxImageEffectContextFilter");
  ASSERT_TRUE(f) << f.status().message();
  EXPECT_EQ(f.value()->clips.size(), 2u);
  EXPECT_EQ(f.value()->find_clip("Mask"), nullptr);
}

TEST(Describe, ParametersInDefinitionOrder) {
  auto d = plugin(kCInvert).describe();
  ASSERT_TRUE(d) << d.status().message();
  const EffectDescriptor& desc = *d.value();
  std::vector<std::string> names;
  for (const auto& p : desc.params) names.push_back(p.name);
  EXPECT_EQ(names, (std::vector<std::string>{"mix", "mode", "tint", "advanced", "shift", "clampOutput", "reset",
                                             "analyse", "Controls"}));

  const ParamInfo* mix = desc.find_param("mix");
  ASSERT_NE(mix, nullptr);
  EXPECT_EQ(mix->type, "OfxParamTypeDouble");
  EXPECT_EQ(mix->label, "Mix");
  EXPECT_EQ(mix->hint, "0 keeps the input, 1 inverts fully");
  EXPECT_EQ(mix->dimension, 1);
  EXPECT_EQ(mix->default_value[0], 1.0);
  EXPECT_TRUE(mix->has_range);
  EXPECT_EQ(mix->min[0], 0.0);
  EXPECT_EQ(mix->max[0], 1.0);
  EXPECT_EQ(mix->display_min[0], 0.0);
  EXPECT_EQ(mix->display_max[0], 1.0);
  EXPECT_TRUE(mix->animates);
  EXPECT_FALSE(mix->secret);
  EXPECT_EQ(mix->double_type, "OfxParamDoubleTypePlain");
  EXPECT_EQ(mix->page, "Controls");
  EXPECT_EQ(mix->parent, "");

  const ParamInfo* mode = desc.find_param("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->type, "OfxParamTypeChoice");
  EXPECT_EQ(mode->options, (std::vector<std::string>{"RGB", "RGBA", "Unsupported"}));
  EXPECT_EQ(mode->default_value[0], 0.0);
  EXPECT_TRUE(mode->is_integer());

  const ParamInfo* tint = desc.find_param("tint");
  ASSERT_NE(tint, nullptr);
  EXPECT_EQ(tint->type, "OfxParamTypeRGB");
  EXPECT_EQ(tint->dimension, 3);
  EXPECT_EQ(tint->default_value, (std::array<double, 4>{1, 1, 1, 0}));

  const ParamInfo* shift = desc.find_param("shift");
  ASSERT_NE(shift, nullptr);
  EXPECT_EQ(shift->type, "OfxParamTypeInteger");
  EXPECT_EQ(shift->parent, "advanced");
  EXPECT_EQ(shift->page, "Controls");  // through its group
  EXPECT_EQ(shift->min[0], -1000.0);
  EXPECT_EQ(shift->max[0], 1000.0);
  EXPECT_EQ(shift->display_min[0], -100.0);

  const ParamInfo* clamp = desc.find_param("clampOutput");
  ASSERT_NE(clamp, nullptr);
  EXPECT_EQ(clamp->type, "OfxParamTypeBoolean");
  EXPECT_EQ(clamp->parent, "advanced");

  const ParamInfo* reset = desc.find_param("reset");
  ASSERT_NE(reset, nullptr);
  EXPECT_EQ(reset->type, "OfxParamTypePushButton");
  EXPECT_FALSE(reset->has_value());
  EXPECT_EQ(reset->dimension, 0);

  const ParamInfo* group = desc.find_param("advanced");
  ASSERT_NE(group, nullptr);
  EXPECT_EQ(group->type, "OfxParamTypeGroup");

  const ParamInfo* page = desc.find_param("Controls");
  ASSERT_NE(page, nullptr);
  EXPECT_EQ(page->type, "OfxParamTypePage");
  EXPECT_EQ(page->children, (std::vector<std::string>{"mix", "mode", "tint", "advanced", "reset", "analyse"}));
}

TEST(Describe, EffectProperties) {
  auto d = plugin(kCInvert).describe();
  ASSERT_TRUE(d) << d.status().message();
  const EffectDescriptor& desc = *d.value();
  EXPECT_EQ(desc.thread_safety, "OfxImageEffectRenderFullySafe");
  EXPECT_TRUE(desc.supports_tiles);
  EXPECT_TRUE(desc.supports_multi_resolution);
  EXPECT_FALSE(desc.temporal_clip_access);
  EXPECT_FALSE(desc.host_frame_threading);
  EXPECT_EQ(desc.sequential_render, 0);
  EXPECT_EQ(desc.grouping, "celfx/test");
  EXPECT_EQ(desc.pixel_depths, std::vector<std::string>{"OfxBitDepthFloat"});
}

TEST(Describe, UnsupportedContextFailsClearly) {
  auto g = plugin(kCInvert).describe("OfxImageEffectContextGenerator");
  ASSERT_FALSE(g);
  EXPECT_TRUE(contains(g.status().message(), kCInvert)) << g.status().message();
  EXPECT_TRUE(contains(g.status().message(), "OfxImageEffectContextGenerator")) << g.status().message();
  EXPECT_THROW((void)g.value(), HostError);
  auto i = plugin(kCInvert).create_instance("OfxImageEffectContextPaint");
  EXPECT_FALSE(i);
}

TEST(Describe, InstanceSeesTheDescriptorAndDefaults) {
  auto inst = make_instance(kCInvert, "OfxImageEffectContextFilter");
  EXPECT_EQ(inst->context(), "OfxImageEffectContextFilter");
  EXPECT_EQ(inst->plugin_id(), kCInvert);
  EXPECT_EQ(inst->descriptor().clips.size(), 2u);
  EXPECT_EQ(inst->value("mix", 0)->v[0], 1.0);
  EXPECT_EQ(inst->value("tint", 0)->count, 3);
  EXPECT_EQ(inst->value("shift", 0)->v[0], 0.0);
  EXPECT_FALSE(inst->value("reset", 0));
  EXPECT_FALSE(inst->value("nope", 0));
  EXPECT_TRUE(inst->connected("Output"));
  EXPECT_FALSE(inst->connected("Source"));
}

}  // namespace
}  // namespace celfx::host::test
