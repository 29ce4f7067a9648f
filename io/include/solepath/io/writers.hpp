// Open-format writers for results and dumps: CSV with units in the header, binary PLY with
// double coordinates, binary STL; atomic file writes.
#pragma once

#include "solepath/geometry/types.hpp"
#include "solepath/kinematics/stages.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace solepath::io {

/// Shortest text that reads back to the same double ("nan", "inf", "-inf" for the others);
/// locale-independent.
std::string format_number(double value);

/// CSV built row by row: a header row, '.' decimals, numbers at full precision.
class CsvWriter {
 public:
  explicit CsvWriter(const std::vector<std::string>& header);
  CsvWriter& add(double value);
  CsvWriter& add(long long value);
  CsvWriter& add(int value) { return add(static_cast<long long>(value)); }
  CsvWriter& add(std::size_t value) { return add(static_cast<long long>(value)); }
  CsvWriter& add(const std::string& text);  ///< quoted when it holds ',', '"' or a newline
  CsvWriter& add(const Eigen::Vector3d& v);  ///< three columns
  void end_row();
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::size_t columns_ = 0, in_row_ = 0;
  void separator();
};

/// Binary little-endian PLY, vertices as doubles; normals when given (same size as points).
std::string ply_mesh(const geometry::TriMesh& mesh);
std::string ply_points(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector3d>& normals = {});

/// Point sets for scans in the file's own unit: PCD 0.7 ASCII (FIELDS x y z, and normal_x
/// normal_y normal_z when normals are given), and XYZ text (x y z per line).
std::string pcd_points(const std::vector<Eigen::Vector3d>& points,
                       const std::vector<Eigen::Vector3d>& normals = {});
std::string xyz_points(const std::vector<Eigen::Vector3d>& points);

/// Binary STL (float32, as the format defines).
std::string stl_binary(const geometry::TriMesh& mesh, const std::string& header_text);

/// path.csv of DESIGN.md: i,s_mm,x_mm,y_mm,z_mm,nx,ny,nz,tx,ty,tz (mesh frame).
std::string path_csv(const geometry::RimPath& path);

/// trajectory.csv of DESIGN.md: i,segment,t_s,x_mm,y_mm,z_mm,qw,qx,qy,qz,j1_deg..j6_deg
/// (TCP pose in the base frame, quaternion with qw >= 0, joints in the robot's convention).
std::string trajectory_csv(const kinematics::Trajectory& trajectory);

/// Writes `bytes` to a temporary name beside `path` and renames it into place, creating parent
/// folders. Throws FileError naming the path. While the temporary exists its name is recorded for
/// remove_unfinished_outputs(), and so is `path` itself when it lies in the guarded folder.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

// ---- interrupted runs ------------------------------------------------------------------------
// A run stopped by SIGINT or SIGTERM must leave no temporary and no partial program. The
// signal handler (pipeline/src/main.cpp) can only reach process-wide, preallocated data, so
// write_file_atomic records what it has in flight in a fixed table (the one piece of global
// state in solepath, because a signal handler allows nothing else). Paths longer than 1023 bytes,
// or more than 256 files in flight at once, go unrecorded.

/// Files written into `folder` (OUT/programs) from now on belong to an unfinished run:
/// remove_unfinished_outputs() deletes them too. Call before the run starts.
void guard_unfinished_outputs(const std::filesystem::path& folder);
/// The run has finished: its files stay, whatever happens next.
void release_unfinished_outputs() noexcept;
/// Async-signal-safe: deletes every temporary write_file_atomic has open, every file it wrote
/// into the guarded folder, and then that folder if it is empty.
void remove_unfinished_outputs() noexcept;

}  // namespace solepath::io
