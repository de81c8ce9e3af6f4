// SPDX-License-Identifier: Apache-2.0
#pragma once
// The test-only effects of the adapter test bundle (CelfxAdapterTest): their
// identifiers and parameter names, shared by the bundle and the tests.
//
// Probe (kProbeId) has two clips (Source RGBA; Matte, an optional Alpha
// mask), a parameter of every ParamType on two pages, spatial parameters and
// three output layers:
//   rgba  (R,G,B,A): Source * gain, alpha kept; Source's layer "Lines"
//                    instead when the host offers it (fetch_layer), its
//                    last channel repeated when it has fewer than 4.
//   info  (X,Y,Z)  : X = radius (scaled), Y = offset.x (scaled),
//                    Z = count + 100*invert + 1000*mode. The default layer.
//   matte (A)      : the Matte clip's alpha, 0.25 where it has none.
// RoD = Source RoD grown by `margin` (a spatial Int), 64x48 without Source.
// RoI: Source = window grown by margin, Matte = window.
// Frames needed: Source {t-1, t+1}; Matte {t, t} and {t+5, t+5}.
// Identity when `identity` is on: Source at t + 2.
// `fail` makes render fail in one way each (see Fail).
// changed() throws for `explode`; begin_sequence() throws when first > last.

namespace probe {

inline constexpr const char* kBundle = "CelfxAdapterTest";
inline constexpr const char* kProbeId = "org.celfx.test.AdapterProbe";
inline constexpr const char* kBrokenId = "org.celfx.test.AdapterBroken";  ///< invalid description
inline constexpr const char* kNoCreateId = "org.celfx.test.AdapterNoCreate";  ///< create() throws

inline constexpr const char* kGain = "gain";          // Double 1, range 0..10, display 0..4
inline constexpr const char* kCount = "count";        // Int 3, range 0..10
inline constexpr const char* kInvert = "invert";      // Bool false
inline constexpr const char* kMode = "mode";          // Choice {add, multiply, screen} = 1
inline constexpr const char* kOffset = "offset";      // Double2D (0,0), Position
inline constexpr const char* kRadius = "radius";      // Double 10, Size, range 0..1000
inline constexpr const char* kVector = "vector";      // Double3D (1,2,3)
inline constexpr const char* kTint = "tint";          // RGB (0.5,0.25,1)
inline constexpr const char* kColor = "color";        // RGBA (0.1,0.2,0.3,0.4)
inline constexpr const char* kText = "text";          // String "hello"
inline constexpr const char* kPath = "path";          // File ""
inline constexpr const char* kMargin = "margin";      // Int 2, spatial, page Advanced
inline constexpr const char* kIdentity = "identity";  // Bool false, page Advanced
inline constexpr const char* kFail = "fail";          // Choice, page Advanced, not animated
inline constexpr const char* kExplode = "explode";    // Bool false, page Advanced, hidden

enum Fail { kNone, kCelfxError, kBadInput, kBadAlloc, kStdError, kUnknown, kAborted, kProgress, kFailCount };

inline constexpr const char* kErrorText = "probe failure: the render was told to fail";
inline constexpr const char* kStdErrorText = "probe std::runtime_error";

}  // namespace probe
