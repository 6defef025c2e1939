// Pictures of Kuka plans (private to the facade; renderPlanSvg / renderPlanHtml of
// duet/facade/render.h call these for a problem of domain "kuka").
//
// Both arms' link frames come from geometry::KukaArm::frames (the forward kinematics
// the planner and the checker use), evaluated in C++ at the plan's sample times; the
// HTML page only projects and draws them. What the files hold: duet/facade/render.h.
#pragma once

#include <string>

#include "duet/core/model.h"
#include "duet/core/solution.h"
#include "duet/facade/render.h"

namespace duet::detail {

/// The arms' colours in every picture (arm 0 blue, arm 1 red).
inline constexpr const char* kArmColour[core::kNumArms] = {"#1f6fb4", "#d0452b"};

/// `s` with the five XML special characters escaped (SVG and HTML text).
std::string xmlEscape(const std::string& s);

/// The top view of a Kuka plan (SVG text). Throws core::InputError for a waypoint
/// that is not 7 finite joint angles.
std::string renderKukaSvg(const core::Problem& problem, const core::Solution& solution,
                          const RenderOptions& options);

/// The self-contained 3-D animation of a Kuka plan (HTML text, inline canvas renderer).
std::string renderKukaHtml(const core::Problem& problem, const core::Solution& solution,
                           const RenderOptions& options);

}  // namespace duet::detail
