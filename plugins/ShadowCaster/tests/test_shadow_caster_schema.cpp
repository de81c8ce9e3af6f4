// SPDX-License-Identifier: Apache-2.0
// What ShadowCaster declares to a host agrees with what it does and what the
// README says (issue 6, item 4): read back through our host from the real
// bundle, as Natron or Nuke would read it.
#include <gtest/gtest.h>

#include <string>

#include "ofx_support/host/host.h"

using namespace celfx::host;

namespace {
const EffectDescriptor& describe() {
  static PluginCache* cache = [] {
    auto* c = new PluginCache;
    c->add_bundle(std::string(CELFX_BUNDLE_DIR) + "/ShadowCaster.ofx.bundle");
    return c;
  }();
  Plugin* p = cache->find("org.celfx.ShadowCaster");
  EXPECT_NE(p, nullptr);
  auto d = p->describe();
  EXPECT_TRUE(d.ok()) << d.status().message();
  return *d.value();
}
}  // namespace

TEST(ShadowCasterSchema, GroundLevelIsAVerticalPosition) {
  const ParamInfo* p = describe().find_param("groundLevel");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->double_type, "OfxParamDoubleTypeYAbsolute");
  const ParamInfo* lateral = describe().find_param("groundLateral");
  ASSERT_NE(lateral, nullptr);
  EXPECT_EQ(lateral->double_type, "OfxParamDoubleTypeX");
}

TEST(ShadowCasterSchema, EveryParameterIsKeyableButTheReferenceFrame) {
  for (const ParamInfo& p : describe().params) {
    if (!p.has_value() || p.secret || p.is_string()) continue;
    if (p.name == "outputLayer") continue;  // the adapter's layer choice
    EXPECT_EQ(p.animates, p.name != "groundReferenceFrame") << p.name;
  }
}

TEST(ShadowCasterSchema, FadeEndHintSaysWhatHappens) {
  const ParamInfo* p = describe().find_param("fadeEnd");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->hint.find("(0: no fade)"), std::string::npos);
  EXPECT_NE(p->hint.find("no fade"), std::string::npos) << p->hint;
}
