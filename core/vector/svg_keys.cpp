// SPDX-License-Identifier: Apache-2.0
#include "core/vector/svg_keys.h"

#include "core/hair/interval_plan.h"
#include "core/io/number_text.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <tuple>

#include <pugixml.hpp>

#if CELFX_HAIR_SVG
#include <cairo.h>
#include <librsvg/rsvg.h>
#endif

namespace celfx::vector {
namespace {

std::string frame_text(double f) { return std::to_string(long(std::lround(f))); }

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\n") - b + 1);
}

}  // namespace

Status parse_key_svg(std::vector<std::pair<double, std::string>>& keys, const std::string& spec) {
  keys.clear();
  std::stringstream in(spec);
  std::string entry;
  while (std::getline(in, entry, ';')) {
    entry = trim(entry);
    if (entry.empty()) continue;
    const auto colon = entry.find(':');
    if (colon == std::string::npos)
      return Status::bad_param("keySVG: entry '" + entry + "' is not 'frame:file.svg'");
    const std::string f = trim(entry.substr(0, colon)), file = trim(entry.substr(colon + 1));
    const std::optional<double> frame = parse_number(f);
    if (!frame || *frame != std::round(*frame))
      return Status::bad_param("keySVG: '" + f + "' in entry '" + entry + "' is not a whole frame");
    if (file.empty()) return Status::bad_param("keySVG: entry '" + entry + "' names no file");
    for (const auto& k : keys)
      if (k.first == *frame) return Status::bad_param("keySVG: frame " + f + " is given twice");
    keys.emplace_back(*frame, file);
  }
  std::sort(keys.begin(), keys.end());
  return Status::ok();
}

bool svg_supported() {
#if CELFX_HAIR_SVG
  return true;
#else
  return false;
#endif
}

Status rasterise_svg_locks(std::vector<KeyLock>& locks, const std::string& path, const Roi& frame,
                           double key_frame) {
  locks.clear();
  const std::string where = "keySVG: key frame " + frame_text(key_frame) + " (" + path + ")";
#if !CELFX_HAIR_SVG
  (void)frame;
  return Status::bad_input(where + ": this build has no SVG support (librsvg and cairo were not found)");
#else
  // The locks: id'd elements under the root, in document (stacking) order.
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(path.c_str());
  if (!parsed) {
    std::ifstream probe(path);
    if (!probe) return Status::bad_input(where + ": cannot open the file");
    return Status::bad_input(where + ": malformed SVG: " + parsed.description() + " at byte " +
                             std::to_string(parsed.offset));
  }
  const pugi::xml_node root = doc.document_element();
  if (std::strcmp(root.name(), "svg") != 0 && std::strstr(root.name(), ":svg") == nullptr)
    return Status::bad_input(where + ": the root element is <" + std::string(root.name()) + ">, not <svg>");
  std::vector<std::string> ids;
  static const std::set<std::string> drawable = {"path", "g", "polygon", "ellipse", "circle", "rect", "polyline"};
  for (pugi::xml_node n = root.first_child(); n; n = n.next_sibling()) {
    if (n.type() != pugi::node_element || !drawable.count(n.name())) continue;
    const std::string id = n.attribute("id").value();
    if (id.empty())
      return Status::bad_input(where + ": a <" + std::string(n.name()) +
                               "> under the root has no id (each lock needs one, the same in every key)");
    // Locks are matched between keys by id: a repeated one would make two
    // locks of one name (found by fuzz_svg_keys).
    if (std::find(ids.begin(), ids.end(), id) != ids.end())
      return Status::bad_input(where + ": two elements under the root have the id '" + id +
                               "' (each lock needs its own)");
    ids.push_back(id);
  }
  if (ids.empty()) return Status::bad_input(where + ": no lock (no path or group with an id under the root)");

  GError* error = nullptr;
  RsvgHandle* handle = rsvg_handle_new_from_file(path.c_str(), &error);
  if (!handle) {
    const std::string msg = error ? error->message : "unknown error";
    if (error) g_error_free(error);
    return Status::bad_input(where + ": malformed SVG: " + msg);
  }
  const int w = frame.width(), h = frame.height();
  Status status = Status::ok();
  for (const std::string& id : ids) {
    cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h);
    cairo_t* cr = cairo_create(surface);
    RsvgRectangle viewport{0, 0, double(w), double(h)};
    const std::string ref = "#" + id;
    const gboolean ok = rsvg_handle_render_layer(handle, cr, ref.c_str(), &viewport, &error);
    cairo_destroy(cr);
    cairo_surface_flush(surface);
    if (!ok) {
      status = Status::bad_input(where + ": lock '" + id + "': " + (error ? error->message : "cannot render"));
      if (error) g_error_free(error), error = nullptr;
      cairo_surface_destroy(surface);
      break;
    }
    KeyLock lock;
    lock.name = id;
    lock.pixels = Image(frame, 4);
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int row = 0; row < h; ++row) {
      const auto* src = reinterpret_cast<const uint32_t*>(data + ptrdiff_t(row) * stride);
      // Cairo's rows go down; the canonical frame's go up.
      float* d = lock.pixels.pixel(frame.x1, frame.y2 - 1 - row);
      for (int x = 0; x < w; ++x, d += 4) {
        const uint32_t p = src[x];  // premultiplied ARGB, native endian
        d[0] = float((p >> 16) & 255u) / 255.0f;
        d[1] = float((p >> 8) & 255u) / 255.0f;
        d[2] = float(p & 255u) / 255.0f;
        d[3] = float(p >> 24) / 255.0f;
      }
    }
    cairo_surface_destroy(surface);
    if (!hair::finish_lock(lock)) {
      status = Status::bad_input(where + ": lock '" + id + "' draws nothing in the frame");
      break;
    }
    locks.push_back(std::move(lock));
  }
  g_object_unref(handle);
  if (!status) locks.clear();
  return status;
#endif
}

Status svg_interval(SvgInterval& out, const std::string& spec, double t, const Roi& frame, bool first_only) {
  out = SvgInterval{};
  std::vector<std::pair<double, std::string>> svgs;
  if (Status s = parse_key_svg(svgs, spec); !s) return s;
  const Status no_frame = Status::bad_input("keySVG: Keys sets the frame's format: connect an image there");
  if (svgs.empty()) return Status::bad_input("keySVG: no key (frame " + hair::frame_name(t) + ")");
  // parse_key_svg orders them by frame.
  if (first_only || svgs.size() == 1 || t > svgs.back().first) {
    if (frame.empty()) return no_frame;
    const auto& key = first_only ? svgs.front() : svgs.back();
    out.a = out.b = key.first;
    out.one_key = true;
    return rasterise_svg_locks(out.la, key.second, frame, out.a);
  }
  std::vector<double> keys;
  for (const auto& k : svgs) keys.push_back(k.first);
  std::tie(out.a, out.b) = hair::interval_around(keys, t);
  if (frame.empty()) return no_frame;
  auto path_of = [&](double k) {
    return std::find_if(svgs.begin(), svgs.end(), [&](const auto& e) { return e.first == k; })->second;
  };
  if (Status s = rasterise_svg_locks(out.la, path_of(out.a), frame, out.a); !s) return s;
  if (Status s = rasterise_svg_locks(out.lb, path_of(out.b), frame, out.b); !s) return s;
  return hair::match_locks_by_name(out.b_of_a, out.la, out.lb, out.a, out.b);
}

}  // namespace celfx::vector
