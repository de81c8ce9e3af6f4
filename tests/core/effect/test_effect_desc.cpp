// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/effect/effect.h"

using namespace celfx;

namespace {
EffectDesc valid_desc() {
  EffectDesc d;
  d.id = "org.celfx.test.Desc";
  d.label = "Desc";
  d.clips.push_back({"Source", "Image", "", false});
  d.params.push_back(ParamDesc::real("size", "Size", 2.0).range(0, 10).spatial());
  d.params.push_back(ParamDesc::choice("mode", "Mode", {"a", "b"}, 1));
  d.outputs.push_back({"rgba", {"R", "G", "B", "A"}, "Image"});
  return d;
}
}  // namespace

TEST(EffectDesc, ValidDescriptionPasses) {
  EffectDesc d = valid_desc();
  EXPECT_TRUE(d.validate().is_ok()) << d.validate().message();
  EXPECT_EQ(d.find_param("size")->spatial_kind, Spatial::Size);
  EXPECT_EQ(d.find_param("mode")->dimension(), 1);
  EXPECT_EQ(d.find_clip("Source")->label, "Image");
  EXPECT_EQ(d.find_param("missing"), nullptr);
}

TEST(EffectDesc, ValidationNamesTheProblem) {
  {
    EffectDesc d = valid_desc();
    d.clips[0].name = "Character";
    EXPECT_NE(d.validate().message().find("Source"), std::string::npos);
  }
  {
    EffectDesc d = valid_desc();
    d.params.push_back(ParamDesc::real("size", "Again", 0));
    EXPECT_NE(d.validate().message().find("duplicate parameter 'size'"), std::string::npos);
  }
  {
    EffectDesc d = valid_desc();
    d.params[0].default_value[0] = 20;
    EXPECT_NE(d.validate().message().find("'size' default outside"), std::string::npos);
  }
  {
    EffectDesc d = valid_desc();
    d.params.push_back(ParamDesc::integer("outputLayer", "x", 0));
    EXPECT_TRUE(d.validate());
    EXPECT_NE(d.validate({"outputLayer"}).message().find("'outputLayer' is reserved"), std::string::npos);
  }
  {
    EffectDesc d = valid_desc();
    d.outputs.clear();
    EXPECT_FALSE(d.validate().is_ok());
  }
  {
    EffectDesc d = valid_desc();
    d.params.push_back(ParamDesc::choice("c", "C", {}, 0));
    EXPECT_FALSE(d.validate().is_ok());
  }
}

TEST(ParamValues, TypedAccessAndMissingNames) {
  ParamValues v;
  v.set("a", {{1.6, 2.0, 0, 0}, ""});
  v.set("s", {{}, "hello"});
  EXPECT_DOUBLE_EQ(v.real("a"), 1.6);
  EXPECT_EQ(v.integer("a"), 2);
  EXPECT_DOUBLE_EQ(v.real("a", 1), 2.0);
  EXPECT_TRUE(v.boolean("a"));
  EXPECT_EQ(v.string("s"), "hello");
  try {
    (void)v.real("nope");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), StatusCode::BadParam);
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos);
  }
}
