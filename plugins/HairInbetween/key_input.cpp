// SPDX-License-Identifier: Apache-2.0
#include "plugins/HairInbetween/key_input.h"

namespace celfx::hair_inbetween {
namespace {
[[noreturn]] void fail(const Status& s) { throw Error(s.message(), s.code()); }
}  // namespace

bool find_keys(std::vector<double>& keys, ClipFrames& source, const std::vector<std::string>& lock_layers,
               std::pair<double, double> range, const std::function<bool()>& aborted) {
  auto is_key = [&](double t) {
    const InputImage* img = source.at(t);
    if (!img) return false;
    if (hair::has_ink(img->view)) return true;
    for (const std::string& name : lock_layers)
      if (const InputImage* l = source.layer(t, name); l && hair::layer_has_ink(l->view)) return true;
    return false;
  };
  if (Status s = hair::find_key_frames(keys, range.first, range.second, is_key, aborted); !s) {
    if (s.code() == StatusCode::Aborted) return false;
    fail(s);
  }
  return true;
}

const InputImage& key_image(ClipFrames& source, double k) {
  const InputImage* key = source.at(k);
  if (!key) fail(Status::bad_input("key frame " + hair::frame_name(k) + ": Keys has no image there"));
  if (key->view.nchannels() != 4)
    fail(Status::bad_input("the key must be RGBA (key frame " + hair::frame_name(k) + ")"));
  return *key;
}

OneKey one_key(ClipFrames& source, const std::vector<std::string>& lock_layers, double k) {
  const InputImage& key = key_image(source, k);
  const bool raster = lock_layers.empty();
  OneKey one{{}, raster ? "raster" : "layers", key.view.bounds(), k, raster ? &key.view : nullptr};
  const Status s = raster ? hair::split_locks(one.locks, key.view, k)
                          : hair::present_layer_locks(one.locks, lock_layers, key.view, k, source.layer_view());
  if (!s) fail(s);
  return one;
}

}  // namespace celfx::hair_inbetween
