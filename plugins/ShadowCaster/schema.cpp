// SPDX-License-Identifier: Apache-2.0
#include "plugins/ShadowCaster/schema.h"

#include "celfx_ofx/celfx_protocol.h"

namespace celfx::shadow_caster {
namespace {

constexpr const char* kPageLight = "Light";
constexpr const char* kPageGround = "Ground & Camera";
constexpr const char* kPageShadow = "Shadow";
constexpr const char* kPageLag = "Image Lag";
constexpr const char* kPageObjects = "Objects";

}  // namespace

EffectDesc describe() {
  EffectDesc d;
  d.id = "org.celfx.ShadowCaster";
  d.label = "ShadowCaster";
  d.group = "celfx";
  d.version_minor = 1;
  d.help =
      "Casts the shadow of a character layer's alpha onto a virtual ground (and onto background "
      "objects), for a whole sequence at once (Sugisaki 2010, section 4.2). The character stands as a "
      "vertical billboard; the ground starts at the lowest opaque row of its alpha. Outputs: shadow "
      "(matte in A, colour premultiplied), character (passthrough) and comp (character over shadow "
      "over background). Every parameter but the reference frame can be keyed; any frame renders alone.";
  d.clips.push_back({kSource, "Character", "The character layer: its alpha casts the shadow.", false,
                     {Components::RGBA}, /*temporal=*/true});
  d.clips.push_back({kBackground, "Background", "Optional background plate the shadow falls on.", true,
                     {Components::RGBA}});
  d.clips.push_back({kObjects, "Objects",
                     "Optional mattes of background objects that receive the shadow on their own plane: "
                     "R, G, B, A are objects 1-4, or R holds an integer id (see Objects Mode).",
                     true, {Components::RGBA}});
  d.clips.push_back({kScribbles, "Scribbles",
                     "Optional strokes on the background: red = object, blue = background. Turned into an "
                     "object matte (GrabCut) that becomes the next free object.",
                     true, {Components::RGBA}});
  d.temporal_access = true;

  auto& p = d.params;
  // Light (thesis 4.2.32, "Light Source Position").
  p.push_back(ParamDesc::choice(kLightType, "Light Type", {"Point", "Directional"}, 0)
                  .on_page(kPageLight)
                  .with_hint("A point light at a distance, or a directional light (sun)."));
  p.push_back(ParamDesc::real(kLightAzimuth, "Azimuth", 30).range(-360, 360).display(-180, 180).on_page(kPageLight)
                  .with_hint("Degrees around the character: 0 in front (shadow falls behind), 90 on its right "
                             "(shadow falls left), 180 behind it."));
  p.push_back(ParamDesc::real(kLightElevation, "Elevation", 45).range(-90, 90).display(0, 90).on_page(kPageLight)
                  .with_hint("Degrees above the ground; 90 is straight overhead (virtual lights take over near "
                             "it), below 0 casts nothing."));
  p.push_back(ParamDesc::real(kLightDistance, "Distance", 3000).range(1, 1e7).display(100, 20000)
                  .spatial().on_page(kPageLight)
                  .with_hint("Distance of a point light from the character's foot line, in pixels."));
  p.push_back(ParamDesc::real(kOverheadThreshold, "Overhead Threshold", 10).range(0, 90).display(0, 45)
                  .on_page(kPageLight)
                  .with_hint("Within this many degrees of straight above, the light is replaced by virtual "
                             "lights around it that follow the character (section 4.2.32)."));
  p.push_back(ParamDesc::integer(kOverheadCount, "Virtual Lights", 4).range(0, 16).on_page(kPageLight)
                  .with_hint("Number of virtual lights for overhead lighting (0: never replace the light)."));
  p.push_back(ParamDesc::real(kOverheadSpread, "Virtual Light Spread", 150).range(0, 1e6).display(0, 1000)
                  .spatial().on_page(kPageLight).with_hint("Radius of the circle of virtual lights around the median point, in pixels; they are "
                             "raised so that the character's top sees them 20 degrees from the vertical."));

  // Ground and camera (4.2.23, 4.2.32).
  p.push_back(ParamDesc::choice(kGroundMode, "Ground Level", {"Auto (lowest opaque row)", "Manual"}, kGroundAuto)
                  .on_page(kPageGround)
                  .with_hint("Auto: the ground starts at the lowest opaque row of the reference frame's alpha."));
  p.push_back(ParamDesc::choice(kGroundReference, "Reference Frame",
                                {"First frame of Character", "Frame below", "Current frame"}, kReferenceFirstFrame)
                  .on_page(kPageGround)
                  .with_hint("Which frame's alpha sets the auto ground level."));
  p.push_back(ParamDesc::integer(kGroundReferenceFrame, "Frame", 1).range(-1000000, 1000000).on_page(kPageGround)
                  .not_animated().with_hint("The reference frame when Reference Frame is 'Frame below'."));
  p.push_back(ParamDesc::real(kGroundLevel, "Manual Level", 0).range(-1e6, 1e6).display(0, 2160)
                  .spatial(Spatial::Position).vertical().on_page(kPageGround)
                  .with_hint("Height (y, from the bottom of the frame) of the ground line in pixels, when "
                             "Ground Level is Manual."));
  p.push_back(ParamDesc::real(kGroundLateral, "Lateral Translation", 0).range(-1e6, 1e6).display(-500, 500)
                  .spatial().on_page(kPageGround).with_hint("Shifts the shadow sideways, in pixels."));
  p.push_back(ParamDesc::real(kGroundGradient, "Gradient", 0).range(-89, 89).on_page(kPageGround)
                  .with_hint("Tilt of the ground in degrees: up towards a wall behind (positive) or down."));
  p.push_back(ParamDesc::real(kGroundRotation, "Rotation", 0).range(-360, 360).display(-180, 180)
                  .on_page(kPageGround)
                  .with_hint("Rotates the receiving plane about the view axis: 90 a side wall, 180 a ceiling."));
  p.push_back(ParamDesc::real(kCameraFov, "Field of View", 30).range(0, 170).display(0, 90).on_page(kPageGround)
                  .with_hint("Camera field of view in degrees; 0 is orthographic (oblique)."));
  p.push_back(ParamDesc::real(kCameraElevation, "Camera Elevation", 20).range(1, 89).on_page(kPageGround)
                  .with_hint("How far the camera looks down onto the ground, in degrees."));

  // Shadow look (eq. 4.3, 4.4, beyond the thesis: softness and fades).
  p.push_back(ParamDesc::real(kOpacity, "Opacity", 0.8).range(0, 1).on_page(kPageShadow)
                  .with_hint("Initial opacity Iv of eq. 4.3 (the shadow of a character touching the ground)."));
  p.push_back(ParamDesc::choice(kDistanceOpacity, "Distance Opacity", {"Auto (eq. 4.3)", "Manual"}, 0)
                  .on_page(kPageShadow)
                  .with_hint("Auto: the shadow fades as the character's lowest opaque row rises above the "
                             "ground, I = Iv (1 - d). Manual: d is Manual Distance."));
  p.push_back(ParamDesc::real(kManualDistance, "Manual Distance", 0).range(0, 1).on_page(kPageShadow)
                  .with_hint("d of eq. 4.3 when Distance Opacity is Manual (0: on the ground, 1: top)."));
  p.push_back(ParamDesc::rgb(kShadowColor, "Colour", 0.02, 0.02, 0.05).range(0, 1e3).display(0, 1)
                  .on_page(kPageShadow).with_hint("Shadow colour (scene-linear)."));
  p.push_back(ParamDesc::real(kSimplify, "Simplification", 2).range(0, 1000).display(0, 100).spatial()
                  .on_page(kPageShadow)
                  .with_hint("Gaussian sigma on the alpha before projection: rounds the shadow's shape (eq. 4.4)."));
  p.push_back(ParamDesc::real(kBlur, "Blur", 2).range(0, 1000).display(0, 100).spatial().on_page(kPageShadow)
                  .with_hint("Gaussian sigma on the shadow after projection: softens its edge (eq. 4.4)."));
  p.push_back(ParamDesc::real(kLightSize, "Light Size", 0).range(0, 1e5).display(0, 500).spatial()
                  .on_page(kPageShadow)
                  .with_hint("Contact-hardening softness: sharp at the feet, softer with distance from the "
                             "caster, scaled by the light's size in pixels (0: off)."));
  p.push_back(ParamDesc::real(kMaxSoftness, "Max Softness", 40).range(0, 1000).display(0, 200).spatial()
                  .on_page(kPageShadow).with_hint("Cap of the contact-hardening blur sigma, in pixels."));
  p.push_back(ParamDesc::real(kFadeStart, "Fade Start", 0).range(0, 1e6).display(0, 2000).spatial()
                  .on_page(kPageShadow).with_hint("Distance from the contact where the shadow starts to fade."));
  p.push_back(ParamDesc::real(kFadeEnd, "Fade End", 0).range(0, 1e6).display(0, 2000).spatial()
                  .on_page(kPageShadow).with_hint("Distance where the fade reaches Tip Fade; at or below Fade Start there is no fade "
                             "(Tip Fade is ignored)."));
  p.push_back(ParamDesc::real(kTipFade, "Tip Fade", 0).range(0, 1).on_page(kPageShadow)
                  .with_hint("How much the shadow's tip fades away: 0 none, 1 vanishes."));

  // Image lag (eq. 4.6).
  p.push_back(ParamDesc::real2d(kLagDirection, "Direction", 1, 0).range(-1e6, 1e6).display(-1, 1)
                  .on_page(kPageLag).with_hint("Lp of eq. 4.6: direction the copies trail in (normalised)."));
  p.push_back(ParamDesc::real(kLagStep, "Step", 0).range(0, 1e4).display(0, 50).spatial().on_page(kPageLag)
                  .with_hint("Ps of eq. 4.6: pixels between successive copies (0: off)."));
  p.push_back(ParamDesc::integer(kLagRepetitions, "Repetitions", 0).range(0, 256).display(0, 32).on_page(kPageLag)
                  .with_hint("T of eq. 4.6: number of trailing copies."));
  p.push_back(ParamDesc::real(kLagFade, "Fade", 0.7).range(0, 1).on_page(kPageLag)
                  .with_hint("Weight of each copy relative to the one before."));

  // Background objects (4.2.35).
  p.push_back(ParamDesc::choice(kObjectsMode, "Objects Mode", {"Channels R, G, B, A", "Id in R"}, kObjectsChannels)
                  .on_page(kPageObjects)
                  .with_hint("How the Objects clip marks objects: one matte per channel, or an integer id 1-4 "
                             "in R."));
  for (int i = 0; i < kMaxObjects; ++i)
    p.push_back(ParamDesc::real(kObjectDepth[i], "Object " + std::to_string(i + 1) + " Depth", 0)
                    .range(-1e6, 1e6).display(-1000, 1000).spatial().on_page(kPageObjects)
                    .with_hint("Shifts the object's virtual plane backward (positive) or forward, in pixels."));
  p.push_back(ParamDesc::boolean(kScribbleBound, "Scribbles Bound the Object", true).on_page(kPageObjects)
                  .with_hint("Treat everything outside the strokes' hull as background (faster, and ignores "
                             "look-alike objects elsewhere in the plate)."));
  // Declared whether or not the GPU path is built, so projects and scripts
  // stay portable; without it the node says so and renders on the CPU.
  p.push_back(ParamDesc::boolean(kCelfxParamUseGPU, "Use GPU", false).on_page(kPageShadow)
                  .with_hint("Render the shadow map through EGL + OpenGL ES 3; falls back to the CPU with a "
                             "message when no EGL device is present."));

  d.outputs.push_back({kShadowLayer, {"R", "G", "B", "A"}, "Shadow"});
  d.outputs.push_back({kCharacterLayer, {"R", "G", "B", "A"}, "Character"});
  d.outputs.push_back({kCompLayer, {"R", "G", "B", "A"}, "Comp"});
  d.default_output = 2;
  return d;
}

shadow::ShadowCasterParams shadow_params(const ParamValues& v) {
  shadow::ShadowCasterParams p;
  p.light.kind = v.choice(kLightType) == 1 ? shadow::LightKind::Directional : shadow::LightKind::Point;
  p.light.azimuth_deg = v.real(kLightAzimuth);
  p.light.elevation_deg = v.real(kLightElevation);
  p.light.distance = v.real(kLightDistance);
  p.overhead.threshold_deg = v.real(kOverheadThreshold);
  p.overhead.count = v.integer(kOverheadCount);
  p.overhead.spread = v.real(kOverheadSpread);
  p.ground.auto_level = v.choice(kGroundMode) == kGroundAuto;
  p.ground.level = v.real(kGroundLevel);
  p.ground.lateral = v.real(kGroundLateral);
  p.ground.gradient_deg = v.real(kGroundGradient);
  p.ground.rotation_deg = v.real(kGroundRotation);
  p.camera.fov_deg = v.real(kCameraFov);
  p.camera.elevation_deg = v.real(kCameraElevation);
  p.opacity.initial = v.real(kOpacity);
  p.opacity.auto_distance = v.choice(kDistanceOpacity) == 0;
  p.opacity.manual_distance = v.real(kManualDistance);
  const auto c = v.vec(kShadowColor);
  p.colour = {float(c[0]), float(c[1]), float(c[2])};
  p.simplification_sigma = v.real(kSimplify);
  p.blur_sigma = v.real(kBlur);
  p.softness.light_size = v.real(kLightSize);
  p.softness.max_sigma = v.real(kMaxSoftness);
  p.range.start = v.real(kFadeStart);
  p.range.end = v.real(kFadeEnd);
  // The fade runs from Fade Start to Fade End; with no such range (the
  // defaults, 0 and 0) there is no fade at all, whatever Tip Fade says: the
  // core's hard step at Fade Start is no use to a compositor and surprised
  // every user who set Tip Fade first.
  p.range.tip_fade = p.range.end > p.range.start ? v.real(kTipFade) : 0.0;
  p.lag.dir_x = v.real(kLagDirection, 0);
  p.lag.dir_y = v.real(kLagDirection, 1);
  p.lag.step = v.real(kLagStep);
  p.lag.repetitions = v.integer(kLagRepetitions);
  p.lag.fade = v.real(kLagFade);
  for (int i = 0; i < kMaxObjects; ++i) p.object_depths.push_back(v.real(kObjectDepth[i]));
  return p;
}

}  // namespace celfx::shadow_caster
