// SPDX-License-Identifier: Apache-2.0
// PluginCache: finding bundles, checking Info.plist, dlopen, OfxGetPlugin.
//
// Every problem becomes one diagnostic line naming the bundle; nothing here
// throws or stops the scan.
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include <pugixml.hpp>

#include "ofx_support/host/internal.h"

namespace fs = std::filesystem;

namespace celfx::host {

using namespace detail;

namespace {

constexpr const char* kArchDir = "Linux-x86-64";
constexpr const char* kBundleSuffix = ".ofx.bundle";

using OfxSetHostFn = OfxStatus (*)(const OfxHost*);

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

struct PlistInfo {
  bool present = false;
  std::string executable;  ///< CFBundleExecutable, empty when absent
};

// Parses Contents/Info.plist: it must be well-formed XML whose root is
// <plist> holding a <dict>. Returns an error message or "".
std::string read_plist(const fs::path& file, PlistInfo& out) {
  std::error_code ec;
  if (!fs::exists(file, ec)) return "";
  out.present = true;
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_file(file.c_str());
  if (!r) {
    std::ostringstream os;
    os << "Contents/Info.plist is not well-formed XML (" << r.description() << " at byte " << r.offset << ")";
    return os.str();
  }
  const pugi::xml_node plist = doc.child("plist");
  const pugi::xml_node dict = plist.child("dict");
  if (!plist || !dict) return "Contents/Info.plist is not a property list (no <plist><dict>)";
  for (pugi::xml_node key = dict.child("key"); key; key = key.next_sibling("key")) {
    if (std::string(key.child_value()) != "CFBundleExecutable") continue;
    const pugi::xml_node value = key.next_sibling();
    if (std::string(value.name()) != "string") return "Contents/Info.plist: CFBundleExecutable is not a <string>";
    out.executable = value.child_value();
  }
  return "";
}

}  // namespace

struct PluginCache::Impl {
  std::vector<std::unique_ptr<Plugin>> plugins;
  std::vector<PluginInfo> infos;
  std::vector<std::string> diagnostics;
  std::set<std::string> seen_bundles;
  MessageCallback callback;

  void diag(const std::string& bundle, const std::string& what) { diagnostics.push_back(bundle + ": " + what); }

  void add(std::shared_ptr<PluginState> ps) {
    const std::string& id = ps->info.id;
    auto it = std::find_if(plugins.begin(), plugins.end(), [&](const auto& p) { return p->info().id == id; });
    if (it != plugins.end()) {
      const PluginInfo& old = (*it)->info();
      const bool newer = ps->info.version_major > old.version_major ||
                         (ps->info.version_major == old.version_major && ps->info.version_minor > old.version_minor);
      if (!newer) {
        diag(ps->info.bundle_path, "plugin '" + id + "' is also in " + old.bundle_path + "; keeping that one");
        return;
      }
      diag(old.bundle_path, "plugin '" + id + "' is replaced by the newer version in " + ps->info.bundle_path);
      *it = std::unique_ptr<Plugin>(new Plugin(std::move(ps)));
    } else {
      plugins.push_back(std::unique_ptr<Plugin>(new Plugin(std::move(ps))));
    }
    infos.clear();
    for (const auto& p : plugins) infos.push_back(p->info());
  }

  void load_bundle(const fs::path& bundle_path);
  void walk(const fs::path& dir, int depth, std::set<std::string>& visited);
};

void PluginCache::Impl::load_bundle(const fs::path& bundle_path) {
  std::error_code ec;
  const std::string bundle = fs::absolute(bundle_path, ec).lexically_normal().string();
  if (!seen_bundles.insert(bundle).second) return;
  std::string name = bundle_path.filename().string();
  if (name.empty()) name = bundle_path.parent_path().filename().string();
  if (!ends_with(name, kBundleSuffix)) {
    diag(bundle, "not an OFX bundle (the folder name must end in .ofx.bundle)");
    return;
  }
  const std::string base = name.substr(0, name.size() - std::string(kBundleSuffix).size());

  PlistInfo plist;
  if (std::string err = read_plist(fs::path(bundle) / "Contents" / "Info.plist", plist); !err.empty()) {
    diag(bundle, err + "; bundle skipped");
    return;
  }
  const fs::path arch = fs::path(bundle) / "Contents" / kArchDir;
  fs::path binary = arch / (base + ".ofx");
  if (!plist.executable.empty() && plist.executable != base + ".ofx" && plist.executable != base) {
    diag(bundle, "Info.plist names executable '" + plist.executable + "', but the bundle's binary is '" + base +
                     ".ofx'");
    if (!fs::exists(binary, ec) && fs::exists(arch / plist.executable, ec)) binary = arch / plist.executable;
  }
  if (!fs::is_regular_file(binary, ec)) {
    diag(bundle, "no binary Contents/" + std::string(kArchDir) + "/" + base + ".ofx; bundle skipped");
    return;
  }

  dlerror();
  void* handle = dlopen(binary.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* e = dlerror();
    diag(bundle, std::string("cannot load ") + binary.string() + ": " + (e ? e : "dlopen failed"));
    return;
  }
  auto lib = std::make_shared<Library>();
  lib->handle = handle;
  lib->path = binary.string();

  auto get_n = reinterpret_cast<OfxGetNumberOfPluginsFn>(dlsym(handle, "OfxGetNumberOfPlugins"));
  auto get_p = reinterpret_cast<OfxGetPluginFn>(dlsym(handle, "OfxGetPlugin"));
  if (!get_n || !get_p) {
    diag(bundle, std::string("binary does not export ") +
                     (!get_n && !get_p ? "OfxGetNumberOfPlugins nor OfxGetPlugin"
                                       : (!get_n ? "OfxGetNumberOfPlugins" : "OfxGetPlugin")) +
                     "; bundle skipped");
    return;
  }
  if (auto set_host = reinterpret_cast<OfxSetHostFn>(dlsym(handle, "OfxSetHost"))) {
    const OfxStatus st = set_host(host_struct());
    if (is_failure(st)) {
      diag(bundle, std::string("OfxSetHost failed (") + ofx_status_name(st) + "); bundle skipped");
      return;
    }
  }
  const int n = get_n();
  if (n < 0 || n > 100000) {
    diag(bundle, "OfxGetNumberOfPlugins returned " + std::to_string(n) + "; bundle skipped");
    return;
  }
  if (n == 0) diag(bundle, "binary declares no plugin");
  for (int k = 0; k < n; ++k) {
    OfxPlugin* p = get_p(k);
    const std::string which = "plugin #" + std::to_string(k);
    if (!p) {
      diag(bundle, "OfxGetPlugin(" + std::to_string(k) + ") returned NULL");
      continue;
    }
    if (!p->pluginApi || !p->pluginIdentifier || !p->mainEntry) {
      diag(bundle, which + " has a NULL pluginApi, pluginIdentifier or mainEntry; skipped");
      continue;
    }
    if (std::string(p->pluginApi) != kOfxImageEffectPluginApi) continue;  // another API: not ours
    const std::string id = p->pluginIdentifier;
    if (p->apiVersion != kOfxImageEffectPluginApiVersion) {
      diag(bundle, "plugin '" + id + "' wants image effect API version " + std::to_string(p->apiVersion) +
                       "; this host has version 1; skipped");
      continue;
    }
    auto loaded = load_plugin(lib, p, bundle, binary.string(), callback);
    if (!loaded) {
      diag(bundle, "plugin '" + id + "': " + loaded.status().message());
      continue;
    }
    const auto& ctxs = loaded.value()->info.contexts;
    if (std::find(ctxs.begin(), ctxs.end(), kOfxImageEffectContextFilter) == ctxs.end() &&
        std::find(ctxs.begin(), ctxs.end(), kOfxImageEffectContextGeneral) == ctxs.end()) {
      diag(bundle, "plugin '" + id + "' supports none of this host's contexts (Filter, General); listed, but "
                   "it cannot be instantiated");
    }
    add(std::move(loaded.value()));
  }
}

void PluginCache::Impl::walk(const fs::path& dir, int depth, std::set<std::string>& visited) {
  std::error_code ec;
  if (depth > 16) return;
  const fs::path canon = fs::canonical(dir, ec);
  if (ec || !visited.insert(canon.string()).second) return;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    entries.push_back(it->path());
  }
  std::sort(entries.begin(), entries.end());
  for (const auto& e : entries) {
    const std::string name = e.filename().string();
    if (name.empty() || name[0] == '@') continue;
    if (!fs::is_directory(e, ec)) continue;
    if (ends_with(name, kBundleSuffix)) {
      load_bundle(e);
    } else {
      walk(e, depth + 1, visited);
    }
  }
}

PluginCache::PluginCache() : impl_(std::make_unique<Impl>()) {}
PluginCache::~PluginCache() = default;

void PluginCache::scan(const std::vector<std::string>& dirs) {
  std::set<std::string> visited;
  for (const auto& d : dirs) {
    if (d.empty()) continue;
    std::error_code ec;
    if (!fs::is_directory(d, ec)) continue;  // a missing search directory is normal
    if (ends_with(fs::path(d).lexically_normal().filename().string(), kBundleSuffix)) {
      impl_->load_bundle(d);
    } else {
      impl_->walk(d, 0, visited);
    }
  }
}

std::vector<std::string> default_plugin_dirs() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("OFX_PLUGIN_PATH")) {
    std::string s = env;
    size_t start = 0;
    while (start <= s.size()) {
      const size_t colon = s.find(':', start);
      const std::string part = s.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
      if (!part.empty()) dirs.push_back(part);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  dirs.push_back("/usr/OFX/Plugins");
  return dirs;
}

void PluginCache::scan_default() { scan(default_plugin_dirs()); }

void PluginCache::add_bundle(const std::string& bundle_path) { impl_->load_bundle(bundle_path); }

const std::vector<PluginInfo>& PluginCache::plugins() const { return impl_->infos; }

Plugin* PluginCache::find(const std::string& id) {
  for (const auto& p : impl_->plugins)
    if (p->info().id == id) return p.get();
  return nullptr;
}

const std::vector<std::string>& PluginCache::diagnostics() const { return impl_->diagnostics; }

void PluginCache::set_message_callback(MessageCallback cb) {
  impl_->callback = cb;
  for (const auto& p : impl_->plugins) {
    std::lock_guard<std::mutex> lock(p->state_->messages_mutex);
    p->state_->callback = cb;
  }
}

}  // namespace celfx::host
