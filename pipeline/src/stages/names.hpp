// The names of the chain's stages and of report.json's sections, each spelled here and nowhere
// else in src/: a stage's name is its config section, its log prefix, its dump folder
// (NN_name) and its golden-test folder; a section is a top-level key of report.json that users'
// scripts read. The stage table (stage_table.cpp) maps each stage to the sections it writes.
#pragma once

#include <string_view>

namespace solepath::pipeline::names {

// Stages, in chain order.
inline constexpr std::string_view kImport = "import";
inline constexpr std::string_view kOrient = "orient";
inline constexpr std::string_view kExtractRim = "extract_rim";
inline constexpr std::string_view kResample = "resample";
inline constexpr std::string_view kFrames = "frames";
inline constexpr std::string_view kIk = "ik";
inline constexpr std::string_view kTrajectory = "trajectory";
inline constexpr std::string_view kSimulate = "simulate";
inline constexpr std::string_view kExport = "export";

// report.json sections. Where a stage's section carries the stage's own name, it is that name.
inline constexpr std::string_view kInputSection = "input";            ///< by import
inline constexpr std::string_view kOrientSection = kOrient;           ///< by orient
inline constexpr std::string_view kRimSection = "rim";                ///< by extract_rim
inline constexpr std::string_view kPathSection = "path";              ///< by resample
inline constexpr std::string_view kFramesSection = kFrames;           ///< by frames
inline constexpr std::string_view kRobotSection = "robot";            ///< by ik (the robot it used)
inline constexpr std::string_view kCellSection = "cell";              ///< by ik (placement)
inline constexpr std::string_view kIkSection = kIk;                   ///< by ik
inline constexpr std::string_view kTrajectorySection = kTrajectory;   ///< by trajectory
inline constexpr std::string_view kSimulationSection = "simulation";  ///< by simulate
inline constexpr std::string_view kProgramsSection = "programs";      ///< by export
inline constexpr std::string_view kSafetySection = "safety";       ///< by export (its safety gate)
inline constexpr std::string_view kTimingsSection = "timings_ms";  ///< by the runner
inline constexpr std::string_view kErrorKey = "error";             ///< by the runner, on failure
inline constexpr std::string_view kRunStageSection = "run_stage";  ///< by run-stage

}  // namespace solepath::pipeline::names
