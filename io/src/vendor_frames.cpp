// A frame as each controller's frame data (programs.hpp, vendor_frame_lines), in the notation the
// program writers use for the frames their programs assume.
#include "program_writers.hpp"
#include "solepath/io/programs.hpp"

namespace solepath::io {

std::vector<std::string> vendor_frame_lines(const Eigen::Isometry3d& T, FrameRole role) {
  const bool base = role == FrameRole::base;
  std::string fanuc = base ? "Fanuc  UFRAME[1]" : "Fanuc  UTOOL[1]";
  // The remarks split the frame over three lines for the Fanuc comment field; here one line.
  for (const std::string& remark : detail::fanuc_frame_remarks("", T)) fanuc += remark;
  return {
      std::string(base ? "KUKA   BASE_DATA[1]=" : "KUKA   TOOL_DATA[1]=") + detail::krl_frame(T),
      std::string(base ? "ABB    wobjdata uframe " : "ABB    tooldata tframe ") + detail::rapid_pose(T),
      fanuc,
      std::string(base ? "UR     feature " : "UR     TCP ") + detail::urscript_pose(T) + " (m, rad)"};
}

}  // namespace solepath::io
