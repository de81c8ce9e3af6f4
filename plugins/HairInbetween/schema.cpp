// SPDX-License-Identifier: Apache-2.0
#include "plugins/HairInbetween/schema.h"

#include "celfx_ofx/celfx_protocol.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace celfx::hair_inbetween {
namespace {

constexpr const char* kPageKeys = "Keys";
constexpr const char* kPageDynamics = "Dynamics";
constexpr const char* kPageWind = "Wind";
constexpr const char* kPageConvergence = "Convergence";
constexpr const char* kPageClone = "Clone";

}  // namespace

EffectDesc describe() {
  EffectDesc d;
  d.id = "org.celfx.HairInbetween";
  d.label = "HairInbetween";
  d.group = "celfx";
  d.help =
      "Simulation-based in-betweens of hand-drawn hair locks (Sugisaki 2010, sections 3.2 and 5.2). "
      "Keys is a sequence with drawings only at the key frames; each connected region of a key's alpha "
      "is one lock, matched across keys by overlap and order (multi-layer keys: each non-RGBA layer is one "
      "lock, matched by name). Per lock and key interval: the skeleton "
      "(DCE, distance transform, skeleton growing, DSE pruning) gives the joints of a linkage, simulated "
      "under gravity, wind and impulses with a convergence torque that lands it on the next key; the "
      "key's pixels are carried along by an as-rigid-as-possible mesh with the joints as handles. "
      "Outputs: hair (RGBA, premultiplied) and hairMatte (the hair's alpha in R, G, B and A). At a key "
      "frame the output is that key. With one key, and after the last key, the locks move freely from the "
      "key under the anchor (the head, keyed), gravity, wind and impulses, the key their rest pose. Mode Clone motion (section 3.1) moves one key's locks as the locks of the "
      "Reference sequence move: the joint angles measured on the reference become torques per joint and frame, "
      "re-applied to the key's locks with a stiffness and a restoring force that keeps the hairstyle.";
  d.clips.push_back({kSource, "Keys",
                     "The key drawings: a sequence with frames only at the key frames (or every frame, "
                     "with Key Frames set). Clone motion uses the first key.",
                     false, {Components::RGBA}, /*temporal=*/true, false, /*layers=*/{"*"}});
  d.clips.push_back({kReference, "Reference",
                     "Clone motion: a sequence whose locks move as the key's locks should (another character's "
                     "hair, grass, fire: any matte in alpha). Each connected region of its first frame's alpha is "
                     "one reference lock, followed through the frames.",
                     true, {Components::RGBA}, /*temporal=*/true, false, {}});
  d.clips.push_back({kCollider, "Collider",
                     "Optional: a matte (alpha) of the head and body the hair must not enter, per frame (a still "
                     "frame holds). The links are kept out of it, in the in-betweens and the free motion; what a "
                     "key draws over it (the roots, a fringe over the face) is left where it is drawn.",
                     true, {Components::RGBA}, /*temporal=*/true, false, {}});
  d.temporal_access = true;
  d.outputs = {{kHairLayer, {"R", "G", "B", "A"}, "Hair"}, {kMatteLayer, {"R", "G", "B", "A"}, "Hair Matte"}};

  auto& p = d.params;
  p.push_back(ParamDesc::choice(kMode, "Mode", {"In-between", "Clone motion"}, 0).on_page(kPageKeys).not_animated()
                  .with_hint("In-between: simulated in-betweens between the keys. Clone motion: the first key's "
                             "locks move as the Reference's locks do (or as a saved torque track says), from the "
                             "key frame on: frame key + i takes the reference's frame i's motion."));
  p.push_back(ParamDesc::string(kKeyFrames, "Key Frames", "").on_page(kPageKeys).not_animated()
                  .with_hint("Frames of the keys, e.g. '1,13,25'. Empty: the frames where Keys has a drawing (an "
                             "image with some alpha: a sequence with files only at the keys, or blank frames "
                             "between them). Set it for hosts that hold the previous drawing over gaps."));
  p.push_back(ParamDesc::string(kKeySVG, "Key SVGs", "").on_page(kPageKeys).not_animated()
                  .with_hint("Vector keys instead of Keys' pixels: 'frame:file.svg' entries separated by ';', "
                             "e.g. '1:keyA.svg;13:keyB.svg'. One closed path or group per lock directly under the "
                             "root <svg>, with the same id in every key (document order is the stacking order). "
                             "Keys then only sets the format."));
  p.push_back(ParamDesc::boolean(kAutoAnchor, "Auto Anchor", true).on_page(kPageKeys).not_animated()
                  .with_hint("The head anchor is the top centre of the union of the locks of each key. Off: "
                             "the Anchor below. A lock's root (where its linkage starts) is its contour point nearest the "
                             "anchor in key A, and the same place on the lock in key B."));
  p.push_back(ParamDesc::real2d(kAnchor, "Anchor", 0, 0).spatial(Spatial::Position).on_page(kPageKeys)
                  .with_hint("The head, in pixels, when Auto Anchor is off. Animate it to move the head: it is "
                             "read at every simulated frame of the interval, and the roots follow it (moving "
                             "base). Its value at key A picks the roots (each lock's contour point nearest it); key B's are "
                             "the same places on B's locks."));
  p.push_back(ParamDesc::file(kAnchorTrack, "Anchor Track", "").on_page(kPageKeys).not_animated()
                  .with_hint("The head's path from a tracker instead of Anchor (and Auto Anchor): a text file of "
                             "'frame x y' rows (full-resolution pixels as Anchor: origin bottom left, y up; "
                             "blanks, tabs or commas between the numbers, '#' comments), linear between rows and "
                             "held before the first and after the last. Clone motion roots the locks at the "
                             "tracked head's position at the key."));
  p.push_back(ParamDesc::string(kLockRoots, "Lock Roots", "").on_page(kPageKeys).not_animated()
                  .with_hint("Roots given per lock, instead of the anchor: 'lock=x,y' entries separated by ';' "
                             "(pixels as Anchor: origin bottom left, y up), 'lock@frame=x,y' for one key only. A "
                             "lock is named by its layer or SVG id, or by its number (1, 2, ...: key A's alpha "
                             "regions in reading order). The lock's linkage starts at the point (its first joint "
                             "stays there while the head is still); the point must lie on the lock (within 2 px; "
                             "just off it, the nearest contour point). A lock given a root for one key only takes, "
                             "in the other key, the same place on its lock."));
  p.push_back(ParamDesc::string(kContourExport, "Contour Export", "").on_page(kPageKeys).not_animated()
                  .with_hint("For vector pipelines: a path pattern with a frame token, e.g. 'out/contours.####'; "
                             "each rendered frame also writes <pattern>.svg (one closed path per lock, id = the "
                             "lock's layer or SVG id, or 1, 2, ... for alpha regions) and <pattern>.json (the same "
                             "points), in full-resolution pixels with the origin at the top left, y down. At a "
                             "key the key's own outlines, in between key A's outlines deformed. Empty: none."));
  p.push_back(ParamDesc::string(kSimulationCache, "Simulation Cache", "").on_page(kPageKeys).not_animated()
                  .with_hint("A file keeping each key interval's simulation, so that renders (farm tasks, frames "
                             "in any order, later runs) share one: a path with a frame token ('sim/hair.####.hsim': "
                             "key A's frame) or without ('sim/hair.hsim': '.<key A>' is appended), one file per "
                             "interval (the free motion past the last key: the file of the last key). A render reads it "
                             "when it holds this interval's simulation of these keys "
                             "and parameters, and otherwise simulates and (re)writes it; the pixels are the same "
                             "either way. `celfx job` runs the simulations once, in a SharedWork step. Empty: off."));
  // The farm's shared work (core/effect/effect.h): declared for celfx, on
  // only with a simulationCache.
  p.push_back(ParamDesc::string(kCelfxParamSharedWork, "Shared Work",
                                "simulate key intervals once into simulationCache")
                  .not_animated().hidden());
  p.push_back(ParamDesc::string(kCelfxParamSharedWorkSwitch, "Shared Work Switch", kSimulationCache).not_animated().hidden());
  p.push_back(ParamDesc::integer(kJointCount, "Joints", 8).range(2, 40).display(3, 20).on_page(kPageKeys).not_animated()
                  .with_hint("Joints of each lock's linkage, root and tip included (DCE of the trunk)."));
  p.push_back(ParamDesc::boolean(kForkedLocks, "Forked Locks", true).on_page(kPageKeys).not_animated()
                  .with_hint("A lock whose skeleton forks (a branch over a quarter of the trunk's length) moves as a "
                             "tree (thesis Fig. 3-11): each branch a chain of links hanging from the trunk joint it "
                             "leaves from, its joints handles of the mesh. Between keys, when both keys fork alike (as many "
                             "branches, each on the same side near the same joint); otherwise, and in Clone motion, "
                             "the lock moves along its trunk. Off: every lock along its trunk."));
  p.push_back(ParamDesc::real(kMeshSpacing, "Mesh Spacing", 4).range(1, 64).display(2, 16).spatial()
                  .on_page(kPageKeys).not_animated()
                  .with_hint("Spacing of the lock mesh's interior grid and contour points, in pixels."));
  p.push_back(ParamDesc::integer(kArapIterations, "ARAP Iterations", 8).range(1, 100).display(1, 30)
                  .on_page(kPageKeys).not_animated().with_hint("Local/global iterations of the as-rigid-as-possible solve per frame."));
  p.push_back(ParamDesc::integer(kFeatureOversample, "Feature Oversample", 1).range(1, 16).display(1, 8)
                  .on_page(kPageKeys).not_animated()
                  .with_hint("1: the in-betweens are evenly timed simulation frames. k > 1: the interval is "
                             "simulated with k times the frames and the in-betweens are the feature frames "
                             "(Motion Belts, section 3.2.34) among them."));

  p.push_back(ParamDesc::real(kFps, "Frame Rate", 24).range(1, 240).display(12, 60).on_page(kPageDynamics)
                  .not_animated().with_hint("Frames per second of the timing sheet (sets the interval's duration)."));
  p.push_back(ParamDesc::real(kGravity, "Gravity", 980).range(0, 1e5).display(0, 3000).on_page(kPageDynamics)
                  .with_hint("Downward acceleration in full-resolution pixels per second squared."
                             " Animatable: read at every simulated frame of the interval."));
  p.push_back(ParamDesc::real(kLinkRadius, "Link Radius", 2).range(0.1, 100).display(0.5, 10)
                  .on_page(kPageDynamics).not_animated().with_hint("Radius of each link's cylinder (eq. 3-13), pixels."));
  p.push_back(ParamDesc::real(kDensity, "Density", 1).range(1e-3, 1e3).display(0.1, 10).on_page(kPageDynamics).not_animated()
                  .with_hint("Mass per cubic pixel of the links (eq. 3-13)."));
  p.push_back(ParamDesc::real(kStiffness, "Stiffness", 1500).range(0, 1e6).display(0, 10000)
                  .on_page(kPageDynamics).not_animated().with_hint("K_s of eq. 3-14, per cubic pixel of link length."));
  p.push_back(ParamDesc::real(kDamping, "Damping", 15).range(0, 1e4).display(0, 100).on_page(kPageDynamics).not_animated()
                  .with_hint("K_d of eq. 3-15, per cubic pixel of link length."));
  p.push_back(ParamDesc::real(kRootGain, "Root Stiffness Gain", 1).range(0, 100).display(0, 4)
                  .on_page(kPageDynamics).not_animated().with_hint("Spring and damper gain of the root third of the joints (eq. 3-16)."));
  p.push_back(ParamDesc::real(kMiddleGain, "Middle Stiffness Gain", 1).range(0, 100).display(0, 4)
                  .on_page(kPageDynamics).not_animated().with_hint("Gain of the middle third."));
  p.push_back(ParamDesc::real(kTipGain, "Tip Stiffness Gain", 1).range(0, 100).display(0, 4)
                  .on_page(kPageDynamics).not_animated().with_hint("Gain of the tip third."));
  p.push_back(ParamDesc::real(kLimit, "Joint Limit", 85.94366926962348).range(1, 180).display(10, 180).on_page(kPageDynamics).not_animated()
                  .with_hint("Degrees each joint may turn from its rest angle before the soft limit (eq. 3-18) acts."));
  p.push_back(ParamDesc::string(kImpulses, "Impulses", "").on_page(kPageDynamics).not_animated()
                  .with_hint("Impulses 'link frame ix iy' separated by ';': (ix, iy) in pixel-mass per second at "
                             "the middle of link `link` (0 at the root) at `frame` frames after key A."));

  p.push_back(ParamDesc::real(kWindDirection, "Wind Direction", 0).range(-360, 360).display(-180, 180)
                  .on_page(kPageWind).with_hint("Degrees: the way the wind blows, 0 towards +x (right), 90 up."
                                                 " Animatable: read at every simulated frame of the interval."));
  p.push_back(ParamDesc::real(kWindSpeed, "Wind Speed", 0).range(0, 1e5).display(0, 1000).on_page(kPageWind)
                  .with_hint("V of eq. 3-17, full-resolution pixels per second; 0 is no wind."
                             " Animatable: read at every simulated frame of the interval."));
  p.push_back(ParamDesc::real(kGustAmplitude, "Gust Amplitude", 0).range(0, 10).display(0, 2).on_page(kPageWind)
                  .with_hint("The speed varies as speed * max(0, 1 + amplitude * noise(t))."
                             " Animatable: read at every simulated frame of the interval."));
  p.push_back(ParamDesc::real(kGustPeriod, "Gust Period", 0.5).range(0.01, 100).display(0.1, 4).on_page(kPageWind).not_animated()
                  .with_hint("Seconds between the gust noise's knots."));
  p.push_back(ParamDesc::integer(kGustSeed, "Gust Seed", 1).range(0, 1000000).on_page(kPageWind).not_animated()
                  .with_hint("Seed of the gust noise (the same gusts on every platform)."));

  p.push_back(ParamDesc::choice(kConvergence, "Convergence", {"Blend", "Late (thesis)"}, 0)
                  .on_page(kPageConvergence).not_animated()
                  .with_hint("When eq. 3-19's pull towards the next key acts. Blend: from the first frame, rising "
                             "as s^p, the springs' rest pose going from key A's to key B's (a damped interpolation). "
                             "Late (thesis): the lock moves on its own from key A (wind and gusts show), and each "
                             "joint's pull switches on when it comes within Convergence Distance of key B's pose, "
                             "or at Convergence Start at the latest."));
  p.push_back(ParamDesc::real(kConvergenceDistance, "Convergence Distance", 8).range(0, 10000).display(0, 50)
                  .on_page(kPageConvergence).not_animated()
                  .with_hint("Late: a joint's pull switches on within this many pixels (full resolution) of where "
                             "key B's pose puts it."));
  p.push_back(ParamDesc::real(kConvergenceStart, "Convergence Start", 0.6).range(0, 1).on_page(kPageConvergence)
                  .not_animated()
                  .with_hint("Late: the fraction of the interval by which every joint's pull has switched on."));
  p.push_back(ParamDesc::real(kConvergenceCycles, "Convergence Cycles", 8).range(0.1, 100).display(1, 20)
                  .on_page(kPageConvergence).not_animated()
                  .with_hint("f_c T of eq. 3-19's gain: cycles of the full-gain pull over the interval."));
  p.push_back(ParamDesc::real(kConvergenceMinFrequency, "Convergence Min Frequency", 10).range(0.1, 200)
                  .display(1, 40).on_page(kPageConvergence).not_animated().with_hint("Floor of f_c, Hz."));
  p.push_back(ParamDesc::real(kConvergenceExponent, "Convergence Exponent", 2).range(0.1, 10).display(0.5, 6)
                  .on_page(kPageConvergence).not_animated()
                  .with_hint("p of the gain schedule g(s) = s^p: higher leaves the early motion to the dynamics."));
  p.push_back(ParamDesc::real(kArriveAfter, "Arrive After", 0.5).range(0, 1).on_page(kPageConvergence).not_animated()
                  .with_hint("Fraction of the interval from which a joint that reaches the target is held there."));

  p.push_back(ParamDesc::boolean(kReferenceAutoAnchor, "Reference Auto Anchor", true).on_page(kPageClone).not_animated()
                  .with_hint("The reference locks' root (where their linkage starts) is their contour point nearest "
                             "the top centre of each frame's locks. Off: nearest Reference Anchor (e.g. the ground, "
                             "for grass)."));
  p.push_back(ParamDesc::real2d(kReferenceAnchor, "Reference Anchor", 0, 0).spatial(Spatial::Position)
                  .on_page(kPageClone).not_animated()
                  .with_hint("Where the reference locks are rooted, in pixels (origin bottom left, y up), when "
                             "Reference Auto Anchor is off."));
  p.push_back(ParamDesc::integer(kReferenceLock, "Reference Lock", 0).range(0, 1000).display(0, 10).on_page(kPageClone)
                  .not_animated()
                  .with_hint("Which reference lock drives the key's locks: 0 by order (the key's lock i takes the "
                             "reference's lock i, the last one for the rest); k >= 1: reference lock k (alpha "
                             "regions of its first frame in reading order) drives every lock."));
  p.push_back(ParamDesc::integer(kControlPoints, "Control Points", 0).range(0, 40).display(0, 12).on_page(kPageClone)
                  .not_animated()
                  .with_hint("Joints whose measured torque is kept, spread evenly, the root and tip included; the "
                             "torques between are a spline along the lock (section 3.1.32). 0: every joint. The "
                             "reference's linkage has Joints - 1 torque joints (one per link)."));
  p.push_back(ParamDesc::string(kControlJoints, "Control Joints", "").on_page(kPageClone).not_animated()
                  .with_hint("Explicit control joints instead, e.g. '0 1 2 6' (0 = the root's; the root and the tip "
                             "are always kept). Dense near the root and sparse near the tip: harder motion; sparse "
                             "near the root, dense near the tip: softer (Fig. 3-6)."));
  p.push_back(ParamDesc::real(kCloneStiffness, "Clone Stiffness", 0).range(0, 1000).display(0, 4).on_page(kPageClone)
                  .not_animated()
                  .with_hint("L of eq. 3-8: the torques are divided by it; larger is harder (the amplitude goes as "
                             "1/L). 0: the reference lock's length over the key lock's (a longer lock moves softer)."));
  p.push_back(ParamDesc::real(kRestoring, "Restoring", 5).range(0, 1e5).display(0, 200).on_page(kPageClone)
                  .not_animated()
                  .with_hint("k of eq. 3-9, per second squared: pulls each link back to its angle in the key, so "
                             "the hairstyle is kept. 0: the reference's motion alone."));
  p.push_back(ParamDesc::real(kCloneDamping, "Restoring Damping", 1).range(0, 10).display(0, 2).on_page(kPageClone)
                  .not_animated()
                  .with_hint("Damping ratio of the restoring spring: 1 settles back without ringing, 0 is eq. 3-9 "
                             "as printed."));
  p.push_back(ParamDesc::file(kSaveTorques, "Save Torque Track", "").on_page(kPageClone).not_animated()
                  .with_hint("Writes the torques measured on the Reference to this JSON file (format "
                             "celfx.torque_track, version 1; control points applied), for a library of motions. "
                             "With several reference locks, lock n goes to <name>.<n>.json. Empty: none."));
  p.push_back(ParamDesc::file(kLoadTorques, "Load Torque Track", "").on_page(kPageClone).not_animated()
                  .with_hint("Clones a saved torque track instead of measuring the Reference (which is then not "
                             "read): a file, or several separated by ';' (the key's lock i takes file i, the last one "
                             "for the rest; Reference Lock k picks file k)."));
  return d;
}

Mode mode_of(const ParamValues& v) { return v.choice(kMode) == 1 ? Mode::CloneMotion : Mode::Inbetween; }

ReferenceParams reference_params(const ParamValues& v, double render_scale) {
  ReferenceParams r;
  r.joint_count = v.integer(kJointCount);
  r.auto_anchor = v.boolean(kReferenceAutoAnchor);
  r.anchor = Vec2(v.real(kReferenceAnchor, 0), v.real(kReferenceAnchor, 1));
  r.render_scale = render_scale;
  r.fps = v.real(kFps);
  r.radius = v.real(kLinkRadius);
  r.density = v.real(kDensity);
  return r;
}

CloneSettings clone_settings(const ParamValues& v) {
  CloneSettings c;
  c.control_count = v.integer(kControlPoints);
  c.control_joints = parse_control_joints(v.string(kControlJoints));
  c.clone.stiffness = v.real(kCloneStiffness);
  c.clone.restoring = v.real(kRestoring);
  c.clone.damping_ratio = v.real(kCloneDamping);
  c.reference_lock = v.integer(kReferenceLock);
  return c;
}

hair::Forcing forcing_of(const ParamValues& v) {
  hair::Forcing f;
  f.gravity = Vec2(0, -v.real(kGravity));
  f.wind_direction = v.real(kWindDirection) * 3.14159265358979323846 / 180.0;
  f.wind_speed = v.real(kWindSpeed);
  f.gust_amplitude = v.real(kGustAmplitude);
  return f;
}

HairParams hair_params(const ParamValues& v, double render_scale) {
  HairParams h;
  h.key_frames = parse_key_frames(v.string(kKeyFrames));
  h.key_svg = v.string(kKeySVG);
  h.auto_anchor = v.boolean(kAutoAnchor);
  h.anchor = Vec2(v.real(kAnchor, 0), v.real(kAnchor, 1));
  h.roots = parse_lock_roots(v.string(kLockRoots), render_scale);
  h.contour_export = v.string(kContourExport);
  h.simulation_cache = v.string(kSimulationCache);
  h.joint_count = v.integer(kJointCount);
  h.forked_locks = v.boolean(kForkedLocks);
  h.mesh_spacing = std::max(1.0, v.real(kMeshSpacing));
  h.arap_iterations = v.integer(kArapIterations);
  h.feature_oversample = v.integer(kFeatureOversample);
  h.render_scale = render_scale;

  hair::IntervalParams& ip = h.interval;
  ip.fps = v.real(kFps);
  ip.sim.radius = v.real(kLinkRadius);
  ip.sim.density = v.real(kDensity);
  ip.sim.joints.ks = v.real(kStiffness);
  ip.sim.joints.kd = v.real(kDamping);
  ip.sim.joints.part_gain = {v.real(kRootGain), v.real(kMiddleGain), v.real(kTipGain)};
  const double limit = v.real(kLimit) * 3.14159265358979323846 / 180.0;
  ip.sim.joints.limit_low = -limit;
  ip.sim.joints.limit_high = limit;
  set_forcing(ip, forcing_of(v));
  ip.sim.wind.gust_period = v.real(kGustPeriod);
  ip.sim.wind.gust_seed = std::uint64_t(std::max(0, v.integer(kGustSeed)));
  ip.convergence.schedule = v.choice(kConvergence) == 1 ? hair::ConvergenceSchedule::Late : hair::ConvergenceSchedule::Blend;
  ip.convergence.late_distance = v.real(kConvergenceDistance);
  ip.convergence.late_start = v.real(kConvergenceStart);
  ip.convergence.cycles = v.real(kConvergenceCycles);
  ip.convergence.min_frequency = v.real(kConvergenceMinFrequency);
  ip.convergence.gain_exponent = v.real(kConvergenceExponent);
  ip.convergence.arrive_after = v.real(kArriveAfter);
  h.impulses = parse_impulses(v.string(kImpulses));
  return h;
}

}  // namespace celfx::hair_inbetween
