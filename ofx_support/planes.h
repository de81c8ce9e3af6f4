// SPDX-License-Identifier: Apache-2.0
#pragma once
// Natron plane strings (celfx_ofx/multiplane.h) to and from a layer name and
// its channels; shared by the host and the plugin adapter, header-only.
//
//   encode_plane({"shadow", {"R","G","B","A"}})
//     == "NatronOfxImageComponentsPlaneName_shadow_Channel_R_Channel_G_Channel_B_Channel_A"
//
// A label ("_PlaneLabel_") and a channels label ("_ChannelsLabel_") are
// written only when given and skipped when read. A layer name holding
// "_Channel_" or "_PlaneLabel_" cannot be encoded (encode_plane gives "").

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "celfx_ofx/multiplane.h"

namespace celfx::ofx_planes {

struct PlaneDesc {
  std::string name;
  std::vector<std::string> channels;
  std::string label;
};

inline bool is_colour(std::string_view plane) { return plane.empty() || plane == kFnOfxImagePlaneColour; }

inline std::string encode_plane(const PlaneDesc& p) {
  for (std::string_view bad : {kNatronOfxImageComponentsPlaneChannel, kNatronOfxImageComponentsPlaneLabel,
                               kNatronOfxImageComponentsPlaneChannelsLabel})
    if (p.name.find(bad) != std::string::npos || p.label.find(bad) != std::string::npos) return "";
  if (p.name.empty() || p.channels.empty() || p.channels.size() > 4) return "";
  std::string s = std::string(kNatronOfxImageComponentsPlaneName) + p.name;
  if (!p.label.empty() && p.label != p.name) s += std::string(kNatronOfxImageComponentsPlaneLabel) + p.label;
  for (const auto& c : p.channels) s += std::string(kNatronOfxImageComponentsPlaneChannel) + c;
  return s;
}

/// std::nullopt for anything but a well-formed Natron plane string of 1 to 4
/// channels.
inline std::optional<PlaneDesc> decode_plane(std::string_view s) {
  const std::string_view head = kNatronOfxImageComponentsPlaneName;
  const std::string_view chan = kNatronOfxImageComponentsPlaneChannel;
  if (s.substr(0, head.size()) != head) return std::nullopt;
  s.remove_prefix(head.size());
  size_t first = s.find(chan);
  if (first == std::string_view::npos) return std::nullopt;
  std::string_view meta = s.substr(0, first);
  PlaneDesc p;
  const std::string_view lab = kNatronOfxImageComponentsPlaneLabel;
  const std::string_view clab = kNatronOfxImageComponentsPlaneChannelsLabel;
  size_t cut = meta.find(clab);
  if (cut != std::string_view::npos) meta = meta.substr(0, cut);
  cut = meta.find(lab);
  if (cut != std::string_view::npos) {
    p.label = std::string(meta.substr(cut + lab.size()));
    meta = meta.substr(0, cut);
  }
  p.name = std::string(meta);
  s.remove_prefix(first);
  while (!s.empty()) {
    if (s.substr(0, chan.size()) != chan) return std::nullopt;
    s.remove_prefix(chan.size());
    const size_t next = s.find(chan);
    p.channels.emplace_back(s.substr(0, next));
    if (p.channels.back().empty()) return std::nullopt;
    s = next == std::string_view::npos ? std::string_view() : s.substr(next);
  }
  if (p.name.empty() || p.channels.empty() || p.channels.size() > 4) return std::nullopt;
  return p;
}

}  // namespace celfx::ofx_planes
