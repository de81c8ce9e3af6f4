// SPDX-License-Identifier: Apache-2.0
// Parameter values and keyframes: interpolation through the C API the
// plugin uses, validation of host-side sets, and the parameter suite's key
// functions.
#include <cmath>
#include <cstdarg>

#include "ofx_support/host/internal.h"
#include "test_support.h"

namespace celfx::host::test {
namespace {

double at(const Instance& inst, const char* name, double t, int c = 0) {
  auto v = inst.value(name, t);
  EXPECT_TRUE(v) << v.status().message();
  return v ? v->v[size_t(c)] : NAN;
}

TEST(Keys, LinearBetweenKeysConstantOutside) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->set_key("mix", 0, 0.0));
  ASSERT_TRUE(inst->set_key("mix", 10, 1.0));
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 5), 0.5);
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 2.5), 0.25);
  EXPECT_DOUBLE_EQ(at(*inst, "mix", -3), 0.0);
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 20), 1.0);
  EXPECT_EQ(inst->key_times("mix"), (std::vector<double>{0, 10}));
  ASSERT_TRUE(inst->set_key("tint", 0, {0.0, 0.5, 1.0}));
  ASSERT_TRUE(inst->set_key("tint", 4, {1.0, 0.5, 0.0}));
  EXPECT_DOUBLE_EQ(at(*inst, "tint", 1, 0), 0.25);
  EXPECT_DOUBLE_EQ(at(*inst, "tint", 1, 1), 0.5);
  EXPECT_DOUBLE_EQ(at(*inst, "tint", 1, 2), 0.75);
}

TEST(Keys, ThePluginReadsKeyedValuesAtTheRenderTime) {
  auto inst = make_instance(kCInvert);
  auto src = pattern(Roi(0, 0, 8, 8), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src, 0, 10)));
  ASSERT_TRUE(inst->set_key("mix", 0, 0.0));
  ASSERT_TRUE(inst->set_key("mix", 10, 1.0));
  celfx::Image out(Roi(0, 0, 8, 8), 4);
  ASSERT_TRUE(inst->render(2.5, 1.0, out.bounds(), out.view()));
  InvertParams p;
  p.mix = 0.25;
  float want[4];
  cinvert_pixel(src->cview(), 5, 6, p, 0, 1.0f, want);
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(out.pixel(5, 6)[c], want[c], 1e-6);
}

TEST(Keys, IntegersBooleansAndChoicesStep) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->set_key("shift", 0, 0));
  ASSERT_TRUE(inst->set_key("shift", 10, 10));
  EXPECT_EQ(at(*inst, "shift", 9.99), 0.0);
  EXPECT_EQ(at(*inst, "shift", 10), 10.0);
  EXPECT_EQ(at(*inst, "shift", 5), 0.0);
  ASSERT_TRUE(inst->set_key("clampOutput", 0, false));
  ASSERT_TRUE(inst->set_key("clampOutput", 4, true));
  EXPECT_EQ(at(*inst, "clampOutput", 3.9), 0.0);
  EXPECT_EQ(at(*inst, "clampOutput", 4.0), 1.0);
  ASSERT_TRUE(inst->set_key("mode", 0, 0));
  ASSERT_TRUE(inst->set_key("mode", 2, 1));
  EXPECT_EQ(at(*inst, "mode", 1.5), 0.0);
  EXPECT_EQ(at(*inst, "mode", 2.5), 1.0);
  // The plugin sees the stepped value: at t = 9 the shift is still 0.
  auto src = pattern(Roi(0, 0, 16, 8), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src, 0, 20)));
  EXPECT_EQ(inst->region_of_definition(9, 1.0).value(), Roi(0, 0, 16, 8));
  EXPECT_EQ(inst->region_of_definition(10, 1.0).value(), Roi(10, 0, 26, 8));
}

TEST(Keys, SmoothAndConstantInterpolation) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->set_key("mix", 0, 0.0, Interpolation::Smooth));
  ASSERT_TRUE(inst->set_key("mix", 10, 1.0, Interpolation::Smooth));
  EXPECT_NEAR(at(*inst, "mix", 3), 0.3, 1e-12);  // two keys: a straight line
  ASSERT_TRUE(inst->set_key("mix", 20, 0.0, Interpolation::Smooth));
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 10), 1.0);  // through the keys
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 20), 0.0);
  // Catmull-Rom: zero slope at the peak; Hermite value at t=5 with m0=0.1, m1=0.
  EXPECT_NEAR(at(*inst, "mix", 5), 0.5 * 0.0 + 0.125 * 10 * 0.1 + 0.5 * 1.0, 1e-12);
  EXPECT_GT(at(*inst, "mix", 9), at(*inst, "mix", 8));
  EXPECT_GT(at(*inst, "mix", 11), at(*inst, "mix", 12));
  ASSERT_TRUE(inst->set_key("mix", 0, 0.2, Interpolation::Constant));
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 9.5), 0.2);
  ASSERT_TRUE(inst->delete_keys("mix"));
  EXPECT_TRUE(inst->key_times("mix").empty());
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 9.5), 0.0);  // the last key's value stays
}

TEST(Keys, HostSideValuesAreValidated) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->set_value("mix", 2.0));  // clamped to the declared max
  EXPECT_EQ(at(*inst, "mix", 0), 1.0);
  ASSERT_TRUE(inst->set_value("shift", 5000));
  EXPECT_EQ(at(*inst, "shift", 0), 1000.0);
  auto bad_choice = inst->set_value("mode", 3);
  EXPECT_FALSE(bad_choice);
  EXPECT_TRUE(contains(bad_choice.message(), "mode")) << bad_choice.message();
  EXPECT_FALSE(inst->set_value("mix", "text"));
  EXPECT_FALSE(inst->set_value("tint", 1.0));  // needs 3 values
  EXPECT_FALSE(inst->set_value("reset", 1));   // push button: no value
  auto unknown = inst->set_value("nope", 1.0);
  EXPECT_FALSE(unknown);
  EXPECT_TRUE(contains(unknown.message(), "nope"));
  EXPECT_FALSE(inst->set_value("mix", NAN));
  // set_value makes the parameter constant again.
  ASSERT_TRUE(inst->set_key("mix", 0, 0.0));
  ASSERT_TRUE(inst->set_key("mix", 1, 1.0));
  ASSERT_TRUE(inst->set_value("mix", 0.4));
  EXPECT_TRUE(inst->key_times("mix").empty());
  EXPECT_DOUBLE_EQ(at(*inst, "mix", 0.5), 0.4);
}

// The parameter suite on its own: a parameter set without an effect.
struct ParamSuite : ::testing::Test {
  detail::ParamSet set{nullptr, "test params", nullptr};
  const OfxParameterSuiteV1* ps = &detail::g_parameter_suite;
  OfxParamHandle define(const char* type, const char* name) {
    OfxPropertySetHandle props = nullptr;
    EXPECT_EQ(ps->paramDefine(set.handle(), type, name, &props), kOfxStatOK);
    detail::Param* p = set.find(name);
    p->is_instance = true;
    return p->handle();
  }
};

TEST_F(ParamSuite, KeysThroughTheCApi) {
  OfxParamHandle d = define(kOfxParamTypeDouble, "d");
  OfxParamHandle i2 = define(kOfxParamTypeInteger2D, "i2");
  OfxParamHandle s = define(kOfxParamTypeString, "s");
  OfxPropertySetHandle props = nullptr;
  EXPECT_EQ(ps->paramDefine(set.handle(), kOfxParamTypeDouble, "d", &props), kOfxStatErrExists);
  EXPECT_EQ(ps->paramDefine(set.handle(), "OfxParamTypeNoSuch", "x", &props), kOfxStatErrUnknown);
  OfxParamHandle h = nullptr;
  EXPECT_EQ(ps->paramGetHandle(set.handle(), "missing", &h, nullptr), kOfxStatErrUnknown);

  EXPECT_EQ(ps->paramSetValueAtTime(d, 0.0, 1.0), kOfxStatOK);
  EXPECT_EQ(ps->paramSetValueAtTime(d, 4.0, 3.0), kOfxStatOK);
  EXPECT_EQ(ps->paramSetValueAtTime(d, 8.0, 3.0), kOfxStatOK);
  unsigned n = 0;
  EXPECT_EQ(ps->paramGetNumKeys(d, &n), kOfxStatOK);
  EXPECT_EQ(n, 3u);
  double t = -1;
  EXPECT_EQ(ps->paramGetKeyTime(d, 1, &t), kOfxStatOK);
  EXPECT_EQ(t, 4.0);
  EXPECT_EQ(ps->paramGetKeyTime(d, 3, &t), kOfxStatErrBadIndex);
  int index = -1;
  EXPECT_EQ(ps->paramGetKeyIndex(d, 4.0, 0, &index), kOfxStatOK);
  EXPECT_EQ(index, 1);
  EXPECT_EQ(ps->paramGetKeyIndex(d, 4.0, -1, &index), kOfxStatOK);
  EXPECT_EQ(index, 0);
  EXPECT_EQ(ps->paramGetKeyIndex(d, 4.0, 1, &index), kOfxStatOK);
  EXPECT_EQ(index, 2);
  EXPECT_EQ(ps->paramGetKeyIndex(d, 5.0, 0, &index), kOfxStatFailed);
  EXPECT_EQ(ps->paramGetKeyIndex(d, 9.0, 1, &index), kOfxStatFailed);
  double v = 0;
  EXPECT_EQ(ps->paramGetValueAtTime(d, 2.0, &v), kOfxStatOK);
  EXPECT_DOUBLE_EQ(v, 2.0);
  EXPECT_EQ(ps->paramGetDerivative(d, 2.0, &v), kOfxStatOK);
  EXPECT_NEAR(v, 0.5, 1e-6);
  EXPECT_EQ(ps->paramGetIntegral(d, 0.0, 8.0, &v), kOfxStatOK);
  EXPECT_NEAR(v, 4.0 * 2.0 + 4.0 * 3.0, 1e-3);
  // Times that are not finite (fuzz_ofx_suites,
  // regress/ofx_suites/key-at-nan-time-reads-past-keys): no key there, and
  // evaluating there gives the first key's value.
  EXPECT_EQ(ps->paramSetValueAtTime(d, std::nan(""), 5.0), kOfxStatErrValue);
  EXPECT_EQ(ps->paramSetValueAtTime(d, HUGE_VAL, 5.0), kOfxStatErrValue);
  EXPECT_EQ(ps->paramGetNumKeys(d, &n), kOfxStatOK);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(ps->paramGetValueAtTime(d, std::nan(""), &v), kOfxStatOK);
  EXPECT_DOUBLE_EQ(v, 1.0);
  EXPECT_EQ(ps->paramCopy(d, define(kOfxParamTypeDouble, "copy_source"), HUGE_VAL, nullptr), kOfxStatErrValue);
  EXPECT_EQ(ps->paramDeleteKey(d, 4.0), kOfxStatOK);
  EXPECT_EQ(ps->paramDeleteKey(d, 4.0), kOfxStatErrBadIndex);
  EXPECT_EQ(ps->paramGetValueAtTime(d, 4.0, &v), kOfxStatOK);
  EXPECT_DOUBLE_EQ(v, 2.0);
  EXPECT_EQ(ps->paramDeleteAllKeys(d), kOfxStatOK);
  EXPECT_EQ(ps->paramGetNumKeys(d, &n), kOfxStatOK);
  EXPECT_EQ(n, 0u);

  EXPECT_EQ(ps->paramSetValue(i2, 3, -4), kOfxStatOK);
  int a = 0, b = 0;
  EXPECT_EQ(ps->paramGetValue(i2, &a, &b), kOfxStatOK);
  EXPECT_EQ(a, 3);
  EXPECT_EQ(b, -4);
  EXPECT_EQ(ps->paramGetIntegral(i2, 0.0, 1.0, &a, &b), kOfxStatErrUnsupported);

  EXPECT_EQ(ps->paramSetValueAtTime(s, 0.0, "first"), kOfxStatOK);
  EXPECT_EQ(ps->paramSetValueAtTime(s, 5.0, "second"), kOfxStatOK);
  char* str = nullptr;
  EXPECT_EQ(ps->paramGetValueAtTime(s, 4.9, &str), kOfxStatOK);
  EXPECT_STREQ(str, "first");
  EXPECT_EQ(ps->paramGetValueAtTime(s, 5.0, &str), kOfxStatOK);
  EXPECT_STREQ(str, "second");

  // Copy with an offset.
  OfxParamHandle d2 = define(kOfxParamTypeDouble, "d2");
  EXPECT_EQ(ps->paramSetValueAtTime(d, 1.0, 10.0), kOfxStatOK);
  EXPECT_EQ(ps->paramSetValueAtTime(d, 2.0, 20.0), kOfxStatOK);
  EXPECT_EQ(ps->paramCopy(d2, d, 100.0, nullptr), kOfxStatOK);
  EXPECT_EQ(ps->paramGetKeyTime(d2, 0, &t), kOfxStatOK);
  EXPECT_EQ(t, 101.0);
  EXPECT_EQ(ps->paramCopy(d2, s, 0.0, nullptr), kOfxStatErrValue);
  EXPECT_EQ(ps->paramGetValue(nullptr, &v), kOfxStatErrBadHandle);
  EXPECT_EQ(ps->paramEditBegin(set.handle(), "edit"), kOfxStatOK);
  EXPECT_EQ(ps->paramEditEnd(set.handle()), kOfxStatOK);
  EXPECT_EQ(ps->paramEditEnd(set.handle()), kOfxStatFailed);
}

}  // namespace
}  // namespace celfx::host::test
