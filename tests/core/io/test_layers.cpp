// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "core/io/layers.h"

namespace celfx {
namespace {

TEST(Layers, SplitChannelNames) {
  auto check = [](const std::string& full, const std::string& layer, const std::string& channel) {
    SplitChannelName s = split_exr_channel_name(full);
    EXPECT_EQ(s.layer, layer) << full;
    EXPECT_EQ(s.channel, channel) << full;
  };
  check("R", "rgba", "R");
  check("A", "rgba", "A");
  check("Z", "depth", "Z");
  check("Y", "y", "Y");
  check("mask", "mask", "mask");
  check("shadow.R", "shadow", "R");
  check("N.X", "N", "X");
  check("left.diffuse.R", "left.diffuse", "R");
  check("whitebarmask.left.mask", "whitebarmask.left", "mask");
}

TEST(Layers, ExrChannelNameIsTheInverseOfSplitting) {
  Layer rgba{"rgba", {"R", "G", "B", "A", "Z"}, Image(), StorageType::Half, {}};
  EXPECT_EQ(rgba.exr_channel_name(0), "R");
  EXPECT_EQ(rgba.exr_channel_name(3), "A");
  EXPECT_EQ(rgba.exr_channel_name(4), "rgba.Z");  // bare "Z" would read back as depth
  EXPECT_EQ(rgba.exr_channel_name(5), "");
  Layer depth{"depth", {"Z"}, Image(), StorageType::Float, {}};
  EXPECT_EQ(depth.exr_channel_name(0), "Z");
  Layer y{"y", {"Y"}, Image(), StorageType::Half, {}};
  EXPECT_EQ(y.exr_channel_name(0), "Y");
  Layer shadow{"shadow", {"R", "A"}, Image(), StorageType::Half, {}};
  EXPECT_EQ(shadow.exr_channel_name(1), "shadow.A");
  Layer n{"N", {"X", "Y", "Z"}, Image(), StorageType::Float, {}};
  EXPECT_EQ(n.exr_channel_name(2), "N.Z");
  for (const Layer* l : {&rgba, &depth, &y, &shadow, &n})
    for (size_t i = 0; i < l->channels.size(); ++i) {
      SplitChannelName s = split_exr_channel_name(l->exr_channel_name(i));
      EXPECT_EQ(s.layer, l->name);
      EXPECT_EQ(s.channel, l->channels[i]);
    }
}

TEST(Layers, ChannelIndex) {
  Layer l{"rgba", {"R", "G", "B", "A"}, Image(), StorageType::Half, {}};
  EXPECT_EQ(l.channel_index("R"), 0);
  EXPECT_EQ(l.channel_index("A"), 3);
  EXPECT_EQ(l.channel_index("Z"), -1);
}

TEST(Layers, FindAndPutReplaceInPlace) {
  LayerSet set;
  EXPECT_EQ(set.main(), nullptr);
  set.put(Layer{"shadow", {"A"}, Image(Roi(0, 0, 2, 2), 1), StorageType::Half, {}});
  set.put(Layer{"rgba", {"R", "G", "B", "A"}, Image(Roi(0, 0, 4, 4), 4), StorageType::Half, {}});
  ASSERT_EQ(set.layers.size(), 2u);
  Layer& replaced = set.put(Layer{"shadow", {"R", "G"}, Image(Roi(1, 1, 3, 5), 2), StorageType::Float, {}});
  ASSERT_EQ(set.layers.size(), 2u);
  EXPECT_EQ(&replaced, &set.layers[0]);  // same slot: order kept
  EXPECT_EQ(set.find("shadow")->channels.size(), 2u);
  EXPECT_EQ(set.find("shadow")->storage, StorageType::Float);
  EXPECT_NE(set.main(), nullptr);
  EXPECT_EQ(set.find("nope"), nullptr);
  const LayerSet& cset = set;
  EXPECT_EQ(cset.find("rgba"), set.main());
  EXPECT_EQ(set.data_window(), Roi(0, 0, 4, 5));
}

}  // namespace
}  // namespace celfx
