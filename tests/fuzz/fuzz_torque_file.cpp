// SPDX-License-Identifier: Apache-2.0
// HairInbetween's torque track files (core/motion_clone/torque_file.h): a
// motion library is a folder of JSON files written by other runs, other
// versions or by hand, so the strict reader takes any bytes. A file that
// decodes must satisfy what the format promises (sizes agree, fractions
// start at 0 and increase below 1, at least 3 frames) and encode back to the
// same text (decode(encode(t)) is t, bit for bit); a failure leaves nothing
// behind and names the file.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/motion_clone/torque_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace celfx::motion_clone;
  const std::string text(reinterpret_cast<const char*>(data), size);
  TorqueTrack t;
  const celfx::Status s = decode_torque_track(t, text, "fuzz.json");
  if (!s) {
    if (t.joints() != 0 || t.frames() != 0) std::abort();
    if (s.message().rfind("fuzz.json", 0) != 0) std::abort();
    return 0;
  }
  const int n = t.joints();
  if (n < 1 || t.frames() < kMinReferenceFrames) std::abort();
  if (t.inertia.size() != size_t(n) || t.rest_angle.size() != size_t(n)) std::abort();
  if (t.fraction[0] != 0) std::abort();
  for (int j = 1; j < n; ++j)
    if (!(t.fraction[size_t(j)] > t.fraction[size_t(j) - 1]) || !(t.fraction[size_t(j)] < 1)) std::abort();
  for (const auto& row : t.torque)
    if (row.size() != n) std::abort();
  const std::string once = encode_torque_track(t);
  TorqueTrack again;
  if (!decode_torque_track(again, once, "again.json")) std::abort();
  if (encode_torque_track(again) != once) std::abort();
  return 0;
}
