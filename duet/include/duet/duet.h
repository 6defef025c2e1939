// duet — the library facade: everything `duet solve`, `duet compare`, `duet check`,
// `duet generate` and `duet render` do, as C++ calls (docs/library.md).
//
//   duet::installInterruptHandler();                       // optional: Ctrl-C stops a solve
//   const duet::core::Problem problem = duet::readProblem("examples/picker-6.json");
//   duet::SolveRequest request;                            // defaults: eager tom, 300 s
//   request.termination = duet::Termination::onCancel(&duet::interruptFlag());
//   const duet::SolveReport report = duet::solve(problem, request);
//   if (report.result.has_plan) duet::writeSolution("plan.json", report.solution, problem);
//
// Headers:
//   facade/registry.h  the methods and planners (names, help, domains), makeOracle
//   facade/solve.h     solve / compare: requests, reports, progress
//   facade/io.h        read / write problem and solution files, check, generators
//   facade/render.h    SVG and HTML pictures of picker plans
//   facade/bench.h     `duet bench`: the paper's evaluation as a grid of runs, CSV rows, shards
// The termination condition (duet::Termination, interruptFlag, installInterruptHandler)
// is duet/base/termination.h; bad input throws duet::InputError (duet/base/error.h) or a
// subclass (core::InputError names the file, the field and the value).
#pragma once

#include "duet/base/error.h"
#include "duet/base/termination.h"
#include "duet/facade/bench.h"
#include "duet/facade/io.h"
#include "duet/facade/registry.h"
#include "duet/facade/render.h"
#include "duet/facade/smooth.h"
#include "duet/facade/solve.h"
