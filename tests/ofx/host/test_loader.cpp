// SPDX-License-Identifier: Apache-2.0
// Finding and loading bundles; broken bundles; the host's suites and
// property set.
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "ofx_support/host/internal.h"
#include "test_support.h"

namespace fs = std::filesystem;

namespace celfx::host::test {
namespace {

const PluginInfo* find_info(const PluginCache& c, const std::string& id) {
  for (const auto& i : c.plugins())
    if (i.id == id) return &i;
  return nullptr;
}

std::string diagnostics_text(const PluginCache& c) {
  std::string all;
  for (const auto& d : c.diagnostics()) all += d + "\n";
  return all;
}

std::string diagnostic_for(const PluginCache& c, const std::string& bundle_name) {
  for (const auto& d : c.diagnostics())
    if (contains(d, bundle_name)) return d;
  return "";
}

void write_file(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

const char* kGoodPlist =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<plist version=\"1.0\"><dict>"
    "<key>CFBundleExecutable</key><string>NAME.ofx</string></dict></plist>\n";

std::string plist_for(const std::string& name) {
  std::string s = kGoodPlist;
  s.replace(s.find("NAME"), 4, name);
  return s;
}

TEST(Loader, ListsTheCPlugins) {
  const PluginCache& c = cache();
  const PluginInfo* inv = find_info(c, kCInvert);
  ASSERT_NE(inv, nullptr) << diagnostics_text(c);
  EXPECT_EQ(inv->version_major, 1u);
  EXPECT_EQ(inv->version_minor, 2u);
  EXPECT_EQ(inv->api_version, 1);
  EXPECT_EQ(inv->label, "CInvert");
  EXPECT_EQ(inv->group, "celfx/test");
  EXPECT_TRUE(contains(inv->description, "Inverts"));
  EXPECT_TRUE(inv->supports_context("OfxImageEffectContextFilter"));
  EXPECT_TRUE(inv->supports_context("OfxImageEffectContextGeneral"));
  EXPECT_TRUE(contains(inv->bundle_path, "CInvert.ofx.bundle"));
  EXPECT_TRUE(contains(inv->binary_path, "CInvert.ofx.bundle/Contents/Linux-x86-64/CInvert.ofx"));
  EXPECT_NE(find_info(c, kMisbehaving), nullptr);
  // Another plugin API in the same binary is not an image effect: skipped silently.
  EXPECT_EQ(find_info(c, "org.celfx.test.OtherApi"), nullptr);
  EXPECT_FALSE(contains(diagnostics_text(c), "OtherApi"));
  EXPECT_NE(cache().find(kCInvert), nullptr);
  EXPECT_EQ(cache().find("org.celfx.test.NoSuchPlugin"), nullptr);
}

TEST(Loader, PluginsFailingLoadOrDescribeAreDiagnosed) {
  const PluginCache& c = cache();
  EXPECT_EQ(find_info(c, "org.celfx.test.FailsDescribe"), nullptr);
  EXPECT_EQ(find_info(c, "org.celfx.test.FailsLoad"), nullptr);
  const std::string all = diagnostics_text(c);
  // Each line names the bundle, the plugin, the action and what the plugin said.
  bool describe_seen = false, load_seen = false;
  for (const auto& d : c.diagnostics()) {
    if (contains(d, "FailsDescribe")) {
      describe_seen = true;
      EXPECT_TRUE(contains(d, "CMisbehaving.ofx.bundle")) << d;
      EXPECT_TRUE(contains(d, "OfxActionDescribe")) << d;
      EXPECT_TRUE(contains(d, "licence file /nonexistent/licence missing")) << d;
    }
    if (contains(d, "FailsLoad")) {
      load_seen = true;
      EXPECT_TRUE(contains(d, "CMisbehaving.ofx.bundle")) << d;
      EXPECT_TRUE(contains(d, "OfxActionLoad")) << d;
      EXPECT_TRUE(contains(d, "kOfxStatErrFatal")) << d;
    }
  }
  EXPECT_TRUE(describe_seen) << all;
  EXPECT_TRUE(load_seen) << all;
}

TEST(Loader, BrokenBundlesAreDiagnosedAndTheScanGoesOn) {
  const fs::path root = fs::path(out_dir()) / "ofx_host_broken_bundles";
  fs::remove_all(root);
  // 1. no binary
  write_file(root / "NoBinary.ofx.bundle/Contents/Info.plist", plist_for("NoBinary"));
  // 2. unparsable Info.plist (the binary is fine, the bundle is still refused)
  write_file(root / "BadPlist.ofx.bundle/Contents/Info.plist", "<plist><dict><key>CFBundleExecutable</key>");
  fs::create_directories(root / "BadPlist.ofx.bundle/Contents/Linux-x86-64");
  fs::copy_file(plugin_dir() + "/CInvert.ofx.bundle/Contents/Linux-x86-64/CInvert.ofx",
                root / "BadPlist.ofx.bundle/Contents/Linux-x86-64/BadPlist.ofx");
  // 3. a binary without OfxGetPlugin
  write_file(root / "NoGetPlugin.ofx.bundle/Contents/Info.plist", plist_for("NoGetPlugin"));
  fs::create_directories(root / "NoGetPlugin.ofx.bundle/Contents/Linux-x86-64");
  fs::copy_file(CELFX_TEST_NOGETPLUGIN, root / "NoGetPlugin.ofx.bundle/Contents/Linux-x86-64/NoGetPlugin.ofx");
  // 4. a "binary" that is not a shared object
  write_file(root / "NotElf.ofx.bundle/Contents/Linux-x86-64/NotElf.ofx", "this is not an ELF file\n");
  // 5. skipped by the '@' rule: no diagnostic
  write_file(root / "@Disabled.ofx.bundle/Contents/Info.plist", "garbage");
  // 6. a good bundle nested in sub-folders (recursive search)
  fs::create_directories(root / "studio/tools/Nested.ofx.bundle/Contents/Linux-x86-64");
  fs::copy_file(plugin_dir() + "/CInvert.ofx.bundle/Contents/Linux-x86-64/CInvert.ofx",
                root / "studio/tools/Nested.ofx.bundle/Contents/Linux-x86-64/Nested.ofx");

  PluginCache c;
  c.scan({root.string(), "/nonexistent/ofx/dir"});
  const std::string all = diagnostics_text(c);

  const std::string no_binary = diagnostic_for(c, "NoBinary.ofx.bundle");
  EXPECT_TRUE(contains(no_binary, "no binary")) << all;
  const std::string bad_plist = diagnostic_for(c, "BadPlist.ofx.bundle");
  EXPECT_TRUE(contains(bad_plist, "Info.plist is not well-formed XML")) << all;
  const std::string no_get = diagnostic_for(c, "NoGetPlugin.ofx.bundle");
  EXPECT_TRUE(contains(no_get, "OfxGetPlugin")) << all;
  const std::string not_elf = diagnostic_for(c, "NotElf.ofx.bundle");
  EXPECT_TRUE(contains(not_elf, "cannot load")) << all;
  EXPECT_FALSE(contains(all, "@Disabled")) << all;

  // The scan went on: the nested good bundle loaded.
  const PluginInfo* nested = find_info(c, kCInvert);
  ASSERT_NE(nested, nullptr) << all;
  EXPECT_TRUE(contains(nested->bundle_path, "studio/tools/Nested.ofx.bundle"));
  EXPECT_EQ(c.plugins().size(), 1u);

  // Loading the real bundles too: the same id again is a duplicate, reported.
  c.add_bundle(bundle("CInvert"));
  c.add_bundle(bundle("CMisbehaving"));
  EXPECT_TRUE(contains(diagnostic_for(c, "CInvert.ofx.bundle"), "also in")) << diagnostics_text(c);
  EXPECT_NE(find_info(c, kMisbehaving), nullptr);
  // It still renders.
  auto inst = c.find(kCInvert)->create_instance();
  ASSERT_TRUE(inst) << inst.status().message();
}

TEST(Loader, ScanDefaultReadsOfxPluginPath) {
  // A folder holding only a copy of the CInvert bundle.
  const fs::path dir = fs::path(out_dir()) / "ofx_host_scan_default";
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy(bundle("CInvert"), dir / "CInvert.ofx.bundle", fs::copy_options::recursive);
  const char* old = std::getenv("OFX_PLUGIN_PATH");
  const std::string saved = old ? old : "";
  setenv("OFX_PLUGIN_PATH", ("/nonexistent/a::" + dir.string()).c_str(), 1);
  const auto dirs = default_plugin_dirs();
  ASSERT_EQ(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], "/nonexistent/a");
  EXPECT_EQ(dirs[1], dir.string());
  EXPECT_EQ(dirs[2], "/usr/OFX/Plugins");
  PluginCache c;
  c.scan_default();
  EXPECT_NE(c.find(kCInvert), nullptr);
  if (old) {
    setenv("OFX_PLUGIN_PATH", saved.c_str(), 1);
  } else {
    unsetenv("OFX_PLUGIN_PATH");
  }
}

TEST(Loader, InstancesOutliveTheCache) {
  std::unique_ptr<Instance> inst;
  {
    PluginCache c;
    c.add_bundle(bundle("CInvert"));
    auto r = c.find(kCInvert)->create_instance();
    ASSERT_TRUE(r) << r.status().message();
    inst = std::move(r.value());
  }
  auto img = pattern(Roi(0, 0, 8, 8), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(img)));
  celfx::Image out(Roi(0, 0, 8, 8), 4);
  EXPECT_TRUE(inst->render(0, 1.0, out.bounds(), out.view()).ok());
}

// --- the host itself --------------------------------------------------------------

TEST(Host, FetchSuiteAnswersNullForUnknownSuitesAndVersions) {
  OfxHost* host = detail::host_struct();
  ASSERT_NE(host, nullptr);
  EXPECT_EQ(host->fetchSuite(host->host, "OfxNoSuchSuite", 1), nullptr);
  EXPECT_EQ(host->fetchSuite(host->host, kOfxPropertySuite, 2), nullptr);
  EXPECT_EQ(host->fetchSuite(host->host, kOfxImageEffectSuite, 0), nullptr);
  EXPECT_EQ(host->fetchSuite(host->host, nullptr, 1), nullptr);
  for (auto [name, version] : std::vector<std::pair<const char*, int>>{{kOfxPropertySuite, 1},
                                                                       {kOfxImageEffectSuite, 1},
                                                                       {kOfxParameterSuite, 1},
                                                                       {kOfxMemorySuite, 1},
                                                                       {kOfxMultiThreadSuite, 1},
                                                                       {kOfxMessageSuite, 1},
                                                                       {kOfxMessageSuite, 2},
                                                                       {kOfxProgressSuite, 1},
                                                                       {kOfxProgressSuite, 2},
                                                                       {kOfxTimeLineSuite, 1}}) {
    EXPECT_NE(host->fetchSuite(host->host, name, version), nullptr) << name << " v" << version;
  }
}

TEST(Host, PropertySetDescribesTheHost) {
  OfxHost* host = detail::host_struct();
  auto* ps = static_cast<const OfxPropertySuiteV1*>(host->fetchSuite(host->host, kOfxPropertySuite, 1));
  char* s = nullptr;
  ASSERT_EQ(ps->propGetString(host->host, kOfxPropName, 0, &s), kOfxStatOK);
  EXPECT_STREQ(s, "org.celfx.host");
  ASSERT_EQ(ps->propGetString(host->host, kOfxPropLabel, 0, &s), kOfxStatOK);
  EXPECT_STREQ(s, "celfx");
  int v[2] = {0, 0};
  ASSERT_EQ(ps->propGetIntN(host->host, kOfxPropAPIVersion, 2, v), kOfxStatOK);
  EXPECT_EQ(v[0], 1);
  EXPECT_EQ(v[1], 4);
  auto get_int = [&](const char* name) {
    int x = -99;
    EXPECT_EQ(ps->propGetInt(host->host, name, 0, &x), kOfxStatOK) << name;
    return x;
  };
  EXPECT_EQ(get_int(kOfxImageEffectHostPropIsBackground), 1);
  EXPECT_EQ(get_int(kOfxImageEffectPropSupportsTiles), 1);
  EXPECT_EQ(get_int(kOfxImageEffectPropSupportsMultiResolution), 1);
  EXPECT_EQ(get_int(kOfxImageEffectPropTemporalClipAccess), 1);
  EXPECT_EQ(get_int(kOfxImageEffectPropSupportsMultipleClipDepths), 0);
  EXPECT_EQ(get_int(kOfxImageEffectPropSupportsMultipleClipPARs), 0);
  EXPECT_EQ(get_int(kOfxImageEffectInstancePropSequentialRender), 2);
  EXPECT_EQ(get_int(kOfxImageEffectPropSupportsOverlays), 0);
  EXPECT_EQ(get_int(kOfxParamHostPropMaxParameters), -1);
  EXPECT_EQ(get_int(kOfxParamHostPropSupportsStringAnimation), 1);
  EXPECT_EQ(get_int(kOfxParamHostPropSupportsChoiceAnimation), 1);
  EXPECT_EQ(get_int(kOfxParamHostPropSupportsBooleanAnimation), 1);
  ASSERT_EQ(ps->propGetString(host->host, kOfxImageEffectHostPropNativeOrigin, 0, &s), kOfxStatOK);
  EXPECT_STREQ(s, kOfxImageEffectHostPropNativeOriginBottomLeft);
  int n = 0;
  ASSERT_EQ(ps->propGetDimension(host->host, kOfxImageEffectPropSupportedContexts, &n), kOfxStatOK);
  EXPECT_EQ(n, 2);
  ASSERT_EQ(ps->propGetDimension(host->host, kOfxImageEffectPropSupportedComponents, &n), kOfxStatOK);
  EXPECT_EQ(n, 2);
  ASSERT_EQ(ps->propGetString(host->host, kOfxImageEffectPropSupportedPixelDepths, 0, &s), kOfxStatOK);
  EXPECT_STREQ(s, kOfxBitDepthFloat);
  // Plugins read the host's description; they cannot change it for the
  // plugins loaded after them.
  EXPECT_EQ(ps->propSetString(host->host, kOfxPropName, 0, "evil"), kOfxStatErrValue);
  EXPECT_EQ(ps->propSetInt(host->host, kOfxImageEffectPropSupportsTiles, 0, 0), kOfxStatErrValue);
  const int zeros[2] = {0, 0};
  EXPECT_EQ(ps->propSetIntN(host->host, kOfxPropAPIVersion, 2, zeros), kOfxStatErrValue);
  EXPECT_EQ(ps->propReset(host->host, kOfxPropName), kOfxStatErrValue);
  ASSERT_EQ(ps->propGetString(host->host, kOfxPropName, 0, &s), kOfxStatOK);
  EXPECT_STREQ(s, "org.celfx.host");
  EXPECT_EQ(get_int(kOfxImageEffectPropSupportsTiles), 1);
}

TEST(Host, PropertySuiteIsStrict) {
  const auto* ps = &detail::g_property_suite;
  detail::PropertySet set(detail::SetKind::Generic, "test set");
  set.def_int("fixed2", {1, 2});
  set.def_double("var", {}, -1);
  set.def_string("name", {"abc"});
  OfxPropertySetHandle h = set.handle();

  int i = 0;
  double d = 0;
  char* s = nullptr;
  EXPECT_EQ(ps->propGetInt(h, "missing", 0, &i), kOfxStatErrUnknown);
  EXPECT_EQ(ps->propSetInt(h, "missing", 0, 1), kOfxStatErrUnknown);
  EXPECT_EQ(ps->propGetDouble(h, "fixed2", 0, &d), kOfxStatErrValue);  // wrong type
  EXPECT_EQ(ps->propSetString(h, "fixed2", 0, "x"), kOfxStatErrValue);
  EXPECT_EQ(ps->propGetInt(h, "fixed2", 2, &i), kOfxStatErrBadIndex);
  EXPECT_EQ(ps->propSetInt(h, "fixed2", 2, 5), kOfxStatErrBadIndex);  // fixed dimension
  EXPECT_EQ(ps->propGetInt(h, "fixed2", -1, &i), kOfxStatErrBadIndex);
  EXPECT_EQ(ps->propSetInt(h, "fixed2", 1, 7), kOfxStatOK);
  EXPECT_EQ(ps->propGetInt(h, "fixed2", 1, &i), kOfxStatOK);
  EXPECT_EQ(i, 7);
  EXPECT_EQ(ps->propReset(h, "fixed2"), kOfxStatOK);
  EXPECT_EQ(ps->propGetInt(h, "fixed2", 1, &i), kOfxStatOK);
  EXPECT_EQ(i, 2);
  // Variable dimension grows when set past its end.
  int n = -1;
  EXPECT_EQ(ps->propGetDimension(h, "var", &n), kOfxStatOK);
  EXPECT_EQ(n, 0);
  EXPECT_EQ(ps->propSetDouble(h, "var", 2, 3.5), kOfxStatOK);
  EXPECT_EQ(ps->propGetDimension(h, "var", &n), kOfxStatOK);
  EXPECT_EQ(n, 3);
  const double three[3] = {1, 2, 3};
  double got[3] = {0, 0, 0};
  EXPECT_EQ(ps->propSetDoubleN(h, "var", 3, three), kOfxStatOK);
  EXPECT_EQ(ps->propGetDoubleN(h, "var", 3, got), kOfxStatOK);
  EXPECT_EQ(got[2], 3.0);
  EXPECT_EQ(ps->propGetDoubleN(h, "var", 4, got), kOfxStatErrBadIndex);
  // ... but not without bound (fuzz_ofx_suites, regress/ofx_suites/prop-index-grows-gigabytes).
  EXPECT_EQ(ps->propSetDouble(h, "var", 200000000, 1.0), kOfxStatErrBadIndex);
  EXPECT_EQ(ps->propGetDimension(h, "var", &n), kOfxStatOK);
  EXPECT_EQ(n, 3);
  // Strings are owned by the set.
  EXPECT_EQ(ps->propGetString(h, "name", 0, &s), kOfxStatOK);
  EXPECT_STREQ(s, "abc");
  EXPECT_EQ(ps->propGetDimension(h, "missing", &n), kOfxStatErrUnknown);
  // Bad handles.
  EXPECT_EQ(ps->propGetInt(nullptr, "fixed2", 0, &i), kOfxStatErrBadHandle);
  std::array<uint64_t, 16> not_a_set{};
  EXPECT_EQ(ps->propGetInt(reinterpret_cast<OfxPropertySetHandle>(not_a_set.data()), "fixed2", 0, &i),
            kOfxStatErrBadHandle);
}

}  // namespace
}  // namespace celfx::host::test
