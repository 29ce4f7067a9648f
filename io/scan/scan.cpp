// libsolepath_scan: a point-cloud scan of a sole to a triangle mesh, with PCL.
//
//   read (PCD through PCL; XYZ/CSV text here; PLY point sets arrive as points)
//   -> statistical outlier removal (scale-free: k neighbours, mean + std_mul * sigma)
//   -> for each candidate unit: scale to mm, voxel grid, floor plane, largest cluster; the first
//      unit whose cluster is sole-sized wins
//   -> moving least squares (smooths the scanner's noise, gives normals)
//   -> surface: greedy projection triangulation (default) or Poisson, trimmed to the data
//
// The floor: a scan over a conveyor sees the belt around the sole. RANSAC finds the dominant
// plane; it is taken as the floor when nearly all other points lie on one side of it and the
// object stands inside the plane's own extent (a flat sole top fails the second test: its plane
// does not reach around the object). Floor points and everything below the floor go; of what is
// left, the largest Euclidean cluster is the sole.
#include "solepath_scan.h"

#include <Eigen/Eigenvalues>

#include <pcl/common/centroid.h>
#include <pcl/common/common.h>
#include <pcl/console/print.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/filter.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/gp3.h>
#include <pcl/surface/mls.h>
#include <pcl/surface/poisson.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using CloudNormals = pcl::PointCloud<pcl::PointNormal>;

/// The file is not a usable scan (exit code 3 in the caller).
struct ScanFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr std::size_t kMinPoints = 100;  // far fewer than any scan of a sole

std::string number(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

/// A scan with no depth: every point of the object within a quarter of the floor distance of
/// one plane (a floor seen alone, a sheet of paper, a synthetic plane). Nothing stands there to
/// glue, so the file is refused rather than read as a sole without walls.
void refuse_flat(const pcl::PointCloud<pcl::PointXYZ>& object, bool no_floor,
                 const solepath_scan_request& r) {
  if (object.empty()) return;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : object.points) mean += p.getVector3fMap().cast<double>();
  mean /= static_cast<double>(object.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : object.points) {
    const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - mean;
    cov += d * d.transpose();
  }
  cov /= static_cast<double>(object.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const double thickness = std::sqrt(std::max(solver.eigenvalues()[0], 0.0));
  if (no_floor && thickness < 0.25 * r.floor_distance_mm) {
    throw ScanFileError("all points lie on one plane (" + number(thickness) +
                        " mm RMS off it): nothing stands on it to glue");
  }
}

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

/// XYZ / CSV text: the first three numbers of each line; separators are blanks, commas and
/// semicolons; '#' starts a comment; a first line that is not numeric is a header.
std::vector<Eigen::Vector3d> read_text_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScanFileError("cannot open");
  std::vector<Eigen::Vector3d> cloud;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (auto& c : line) {
      if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    }
    double xyz[3];
    int found = 0;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    bool bad = false;
    while (found < 3) {
      while (p < end && *p == ' ') ++p;
      if (p >= end) break;
      const auto r = std::from_chars(p, end, xyz[found]);
      if (r.ec != std::errc() || (r.ptr < end && *r.ptr != ' ')) {
        bad = true;
        break;
      }
      p = r.ptr;
      ++found;
    }
    if (found == 0 && !bad) continue;  // blank or comment line
    if (found < 3 || bad) {
      if (cloud.empty() && line_number == 1) continue;  // a header row
      throw ScanFileError("line " + std::to_string(line_number) + ": expected x y z numbers");
    }
    cloud.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return cloud;
}

/// The PCD header's counts against the file's size, before PCL's reader allocates from them: a
/// 1 KB file that claims 10^9 points must be refused at once, not after 10 GB of allocation.
void check_pcd_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw ScanFileError("cannot open");
  const auto file_size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  std::uint64_t values_per_point = 0, bytes_per_point = 0;
  std::uint64_t points = 0, width = 0, height = 1;
  bool have_points = false, have_width = false;
  std::vector<std::uint64_t> sizes, counts;
  std::string line, data;
  std::uint64_t header_bytes = 0;
  auto numbers = [&](std::istringstream& words, const std::string& key) {
    std::vector<std::uint64_t> out;
    std::string word;
    while (words >> word) {
      std::uint64_t v = 0;
      const auto r = std::from_chars(word.data(), word.data() + word.size(), v);
      if (r.ec != std::errc() || r.ptr != word.data() + word.size()) {
        throw ScanFileError("PCD header: " + key + " '" + word.substr(0, 20) +
                            "' is not a count");
      }
      out.push_back(v);
    }
    return out;
  };
  // The header is a few hundred bytes; 64 KB without a DATA line is no PCD header.
  while (header_bytes < 65536 && std::getline(in, line)) {
    header_bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key.empty() || key[0] == '#') continue;
    if (key == "SIZE") sizes = numbers(words, key);
    else if (key == "COUNT") counts = numbers(words, key);
    else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      const auto v = numbers(words, key);
      if (v.size() != 1) throw ScanFileError("PCD header: " + key + " needs one count");
      if (key == "WIDTH") width = v[0], have_width = true;
      else if (key == "HEIGHT") height = v[0];
      else points = v[0], have_points = true;
    } else if (key == "DATA") {
      words >> data;
      break;
    }
  }
  if (data.empty()) throw ScanFileError("not a PCD point cloud (no DATA line in its header)");
  if (!have_points && have_width) points = width * height;
  if (have_width && height != 0 && width > UINT64_MAX / height) {
    throw ScanFileError("PCD header: WIDTH x HEIGHT overflows");
  }
  if (have_width && have_points && width * height != points) {
    throw ScanFileError("PCD header: WIDTH x HEIGHT = " + std::to_string(width * height) +
                        " but POINTS = " + std::to_string(points));
  }
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    const std::uint64_t count = i < counts.size() ? counts[i] : 1;
    if (sizes[i] > 8 || count > 1000000) throw ScanFileError("PCD header: a field too large");
    values_per_point += count;
    bytes_per_point += sizes[i] * count;
  }
  const std::uint64_t data_bytes = file_size > header_bytes ? file_size - header_bytes : 0;
  // What the data can hold at most: binary, the points' bytes; ASCII, one digit and one
  // separator per value; compressed (LZF), whose best ratio is under 100 : 1, at most 100 times.
  std::uint64_t most = 0;
  if (data == "ascii") most = data_bytes / std::max<std::uint64_t>(2 * values_per_point, 1) + 1;
  else if (data == "binary") most = data_bytes / std::max<std::uint64_t>(bytes_per_point, 1);
  else if (data == "binary_compressed") most = 100 * data_bytes / std::max<std::uint64_t>(bytes_per_point, 1);
  else throw ScanFileError("PCD header: unknown DATA '" + data.substr(0, 20) + "'");
  if (points > most) {
    throw ScanFileError("PCD header claims " + std::to_string(points) + " points, but the " +
                        std::to_string(file_size) + "-byte file holds at most " +
                        std::to_string(most));
  }
}

/// Every field named `name` of a PCLPointCloud2 as doubles (any of PCL's numeric types); empty
/// when the cloud has no such field.
std::vector<double> pcd_field(const pcl::PCLPointCloud2& cloud, const std::string& name) {
  const auto field = std::find_if(cloud.fields.begin(), cloud.fields.end(),
                                  [&](const pcl::PCLPointField& f) { return f.name == name; });
  std::vector<double> out;
  if (field == cloud.fields.end()) return out;
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (static_cast<std::size_t>(cloud.point_step) * n > cloud.data.size()) {
    throw ScanFileError("the PCD data is shorter than its header says");
  }
  out.resize(n);
  const std::uint8_t* base = cloud.data.data() + field->offset;
  auto read = [&](auto value, std::size_t i) {
    if (field->offset + sizeof value > cloud.point_step) throw ScanFileError("PCD field overruns its point");
    std::memcpy(&value, base + i * cloud.point_step, sizeof value);
    return static_cast<double>(value);
  };
  for (std::size_t i = 0; i < n; ++i) {
    switch (field->datatype) {
      case pcl::PCLPointField::INT8: out[i] = read(std::int8_t{}, i); break;
      case pcl::PCLPointField::UINT8: out[i] = read(std::uint8_t{}, i); break;
      case pcl::PCLPointField::INT16: out[i] = read(std::int16_t{}, i); break;
      case pcl::PCLPointField::UINT16: out[i] = read(std::uint16_t{}, i); break;
      case pcl::PCLPointField::INT32: out[i] = read(std::int32_t{}, i); break;
      case pcl::PCLPointField::UINT32: out[i] = read(std::uint32_t{}, i); break;
      case pcl::PCLPointField::FLOAT32: out[i] = read(float{}, i); break;
      case pcl::PCLPointField::FLOAT64: out[i] = read(double{}, i); break;
      default: throw ScanFileError("PCD field '" + name + "' has an unknown type");
    }
  }
  return out;
}

/// The scan's points as read, in file units and double precision.
std::vector<Eigen::Vector3d> read_points(const solepath_scan_request& r) {
  std::vector<Eigen::Vector3d> points;
  if (r.points) {
    points.reserve(r.point_count);
    for (std::size_t i = 0; i < r.point_count; ++i) {
      points.emplace_back(r.points[3 * i], r.points[3 * i + 1], r.points[3 * i + 2]);
    }
    return points;
  }
  const std::string path = r.path ? r.path : "";
  const std::string ext = lower_extension(path);
  if (ext == "pcd") {
    check_pcd_header(path);
    pcl::PCLPointCloud2 blob;
    pcl::PCDReader reader;
    if (reader.read(path, blob) < 0) throw ScanFileError("cannot read as a PCD point cloud");
    const auto x = pcd_field(blob, "x"), y = pcd_field(blob, "y"), z = pcd_field(blob, "z");
    if (x.empty() && y.empty() && z.empty() && blob.width * blob.height > 0) {
      throw ScanFileError("the PCD has no x, y, z fields");
    }
    if (x.size() != y.size() || x.size() != z.size()) throw ScanFileError("the PCD lacks one of x, y, z");
    points.reserve(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) points.emplace_back(x[i], y[i], z[i]);
    return points;
  }
  if (ext == "xyz" || ext == "csv") return read_text_points(path);
  throw ScanFileError("not a scan format (." + ext + "); scans are PCD, PLY, XYZ or CSV");
}

/// A point that float arithmetic can carry: finite, and (from the cloud's median) small enough
/// that its squared distances, after the largest unit's scale, stay finite as floats.
constexpr double kFarthestFromMedian = 1e15;

/// The points as floats relative to `origin` (the per-axis median, in file units): float
/// precision is then spent on the sole, not on where the scanner's origin happens to be.
/// Non-finite points and points too far for float arithmetic are dropped and counted.
Cloud::Ptr to_float_cloud(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d& origin,
                          std::size_t& dropped) {
  std::vector<double> axis;
  axis.reserve(points.size());
  origin.setZero();
  for (int k = 0; k < 3; ++k) {
    axis.clear();
    for (const auto& p : points) {
      if (p.allFinite()) axis.push_back(p[k]);
    }
    if (axis.empty()) break;
    std::nth_element(axis.begin(), axis.begin() + static_cast<std::ptrdiff_t>(axis.size() / 2), axis.end());
    origin[k] = axis[axis.size() / 2];
  }
  auto cloud = Cloud::Ptr(new Cloud);
  cloud->reserve(points.size());
  dropped = 0;
  for (const auto& p : points) {
    const Eigen::Vector3d d = p - origin;
    if (!d.allFinite() || d.cwiseAbs().maxCoeff() > kFarthestFromMedian) {
      ++dropped;
      continue;
    }
    cloud->push_back(pcl::PointXYZ(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                   static_cast<float>(d.z())));
  }
  return cloud;
}

struct Segmented {
  Cloud::Ptr object;              ///< the sole, mm
  Eigen::Vector3f up{0, 0, 0};    ///< floor normal toward the object (zero when no floor)
  float floor_offset = 0;         ///< the floor is up . p + floor_offset = 0
  std::size_t floor_points = 0, stray_points = 0, other_clusters = 0, other_points = 0;
  double size_mm = 0;             ///< largest extent of the object's axis-aligned box
  std::size_t similar_clusters = 1;  ///< clusters of at least half the largest's points
  std::size_t second_points = 0;  ///< points of the second largest cluster
  std::size_t voxel_points = 0;   ///< the cloud after the voxel grid
  bool only_floor = false;        ///< a floor was found and too little stands on it
};

/// One averaged point per occupied voxel of `leaf` mm, in the order the voxels are first met.
/// Voxel indices are 64-bit and clamped, so no extent overflows them (PCL's VoxelGrid gives up
/// on a cloud wider than 2^31 voxels and keeps every point, with a console warning).
Cloud::Ptr voxel_average(const Cloud& cloud, double leaf) {
  struct Key {
    std::int64_t i, j, k;
    bool operator==(const Key&) const = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& key) const noexcept {
      const auto mix = [](std::uint64_t h, std::int64_t v) {
        return (h ^ static_cast<std::uint64_t>(v)) * 0x9E3779B97F4A7C15ull;
      };
      return static_cast<std::size_t>(mix(mix(mix(0, key.i), key.j), key.k));
    }
  };
  auto index = [leaf](float v) {
    const double cell = std::floor(static_cast<double>(v) / leaf);
    return static_cast<std::int64_t>(std::clamp(cell, -4e18, 4e18));
  };
  std::unordered_map<Key, std::size_t, KeyHash> slot;
  slot.reserve(cloud.size() / 2 + 16);
  std::vector<Eigen::Vector3d> sum;
  std::vector<double> count;
  for (const auto& p : cloud.points) {
    const Key key{index(p.x), index(p.y), index(p.z)};
    const auto [it, added] = slot.try_emplace(key, sum.size());
    if (added) {
      sum.emplace_back(Eigen::Vector3d::Zero());
      count.push_back(0);
    }
    sum[it->second] += p.getVector3fMap().cast<double>();
    count[it->second] += 1;
  }
  auto out = Cloud::Ptr(new Cloud);
  out->reserve(sum.size());
  for (std::size_t c = 0; c < sum.size(); ++c) {
    const Eigen::Vector3f mean = (sum[c] / count[c]).cast<float>();
    out->push_back(pcl::PointXYZ(mean.x(), mean.y(), mean.z()));
  }
  return out;
}

/// Voxel grid, floor, largest cluster - all in mm.
Segmented segment(const Cloud& cloud_mm, const solepath_scan_request& r) {
  Segmented out;
  const Cloud::Ptr voxels = voxel_average(cloud_mm, r.voxel_mm);
  out.voxel_points = voxels->size();
  if (voxels->size() < kMinPoints) {
    out.object = voxels;
    return out;
  }

  auto rest = voxels;
  if (r.remove_floor) {
    pcl::SACSegmentation<pcl::PointXYZ> sac;  // fixed seed: the same file gives the same floor
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setDistanceThreshold(r.floor_distance_mm);
    sac.setMaxIterations(500);
    sac.setOptimizeCoefficients(true);
    sac.setInputCloud(voxels);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients plane;
    sac.segment(inliers, plane);
    if (plane.values.size() == 4 && inliers.indices.size() >= voxels->size() / 20) {
      const Eigen::Vector3f n0(plane.values[0], plane.values[1], plane.values[2]);
      const float norm = n0.norm();
      std::vector<char> is_floor(voxels->size(), 0);
      for (int i : inliers.indices) is_floor[static_cast<std::size_t>(i)] = 1;
      // Signed distances to the plane; the object's side is "above".
      std::vector<float> height(voxels->size());
      std::size_t above = 0, below = 0;
      for (std::size_t i = 0; i < voxels->size(); ++i) {
        height[i] = (n0.dot((*voxels)[i].getVector3fMap()) + plane.values[3]) / norm;
        if (!is_floor[i]) (height[i] > 0 ? above : below) += 1;
      }
      const float side = above >= below ? 1.f : -1.f;
      if (side < 0) std::swap(above, below);
      const Eigen::Vector3f n = side * n0 / norm;
      // The object must stand inside the floor's extent (in the plane's own coordinates).
      const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
      Eigen::AlignedBox2f floor_box, object_box;
      for (std::size_t i = 0; i < voxels->size(); ++i) {
        const Eigen::Vector3f p = (*voxels)[i].getVector3fMap();
        (is_floor[i] ? floor_box : object_box).extend(Eigen::Vector2f(u.dot(p), v.dot(p)));
      }
      const bool one_sided = above > 0 && below <= (above + below) / 10;
      const bool surrounds = !object_box.isEmpty() && floor_box.contains(object_box.center());
      if (one_sided && surrounds) {
        rest = Cloud::Ptr(new Cloud);
        const auto keep_above = static_cast<float>(r.floor_distance_mm);
        for (std::size_t i = 0; i < voxels->size(); ++i) {
          if (!is_floor[i] && side * height[i] > keep_above) rest->push_back((*voxels)[i]);
        }
        out.floor_points = voxels->size() - rest->size();
        out.up = n;
        out.floor_offset = side * plane.values[3] / norm;
      }
    }
  }
  if (rest->size() < kMinPoints) {
    out.object = rest;
    out.only_floor = out.floor_points > 0;
    return out;
  }

  // Strays that survived the statistical filter because they sit close to the object (a few
  // mm off a wall): on the voxel grid a surface point has about a dozen neighbours within two
  // voxels, a stray almost none. Left in, each one pulls the surface toward itself.
  {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> lonely;
    lonely.setInputCloud(rest);
    lonely.setRadiusSearch(2 * r.voxel_mm);
    lonely.setMinNeighborsInRadius(4);
    auto kept = Cloud::Ptr(new Cloud);
    lonely.filter(*kept);
    out.stray_points = rest->size() - kept->size();
    rest = kept;
  }
  if (rest->size() < kMinPoints) {
    out.object = rest;
    return out;
  }

  auto tree = pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(rest);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> clusters;
  clusters.setClusterTolerance(r.cluster_mm);
  clusters.setMinClusterSize(1);
  clusters.setMaxClusterSize(std::numeric_limits<int>::max());
  clusters.setSearchMethod(tree);
  clusters.setInputCloud(rest);
  std::vector<pcl::PointIndices> found;
  clusters.extract(found);  // sorted by size, largest first
  out.object = Cloud::Ptr(new Cloud);
  if (found.empty()) return out;
  pcl::copyPointCloud(*rest, found.front(), *out.object);
  out.other_clusters = found.size() - 1;
  out.other_points = rest->size() - out.object->size();
  out.similar_clusters = 1;
  if (found.size() > 1) out.second_points = found[1].indices.size();
  while (out.similar_clusters < found.size() &&
         2 * found[out.similar_clusters].indices.size() >= found.front().indices.size()) {
    ++out.similar_clusters;
  }
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(*out.object, lo, hi);
  out.size_mm = (hi.getVector3fMap() - lo.getVector3fMap()).maxCoeff();
  return out;
}

/// The cloud's point spacing and noise, from up to 4000 of its points (mm): the spacing is the
/// median distance to the nearest neighbour; the noise is from planes fitted to each sampled
/// point's 16 nearest neighbours: each fit's residual variance s^2 = sum r^2 / (k - 3) estimates
/// sigma^2 (a plane has 3 degrees of freedom), and the median of s^2 over the points, divided by
/// the median of chi^2_(k-3) / (k-3) (0.9496 for k = 16), estimates it robustly - edges, folds
/// and strays only widen the tail the median ignores.
void estimate_spacing_and_noise(const Cloud& cloud_mm, double& spacing_mm, double& noise_mm) {
  spacing_mm = noise_mm = 0;
  if (cloud_mm.size() < 20) return;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud_mm.makeShared());
  constexpr int k = 16;
  constexpr double kMedianChi2Over13 = 0.9496;  // median of chi^2_13 / 13, Wilson-Hilferty
  const std::size_t step = std::max<std::size_t>(1, cloud_mm.size() / 4000);
  std::vector<int> index(k + 1);
  std::vector<float> distance2(k + 1);
  std::vector<double> nearest, variance;
  for (std::size_t i = 0; i < cloud_mm.size(); i += step) {
    if (tree.nearestKSearch(cloud_mm[i], k + 1, index, distance2) < k + 1) continue;
    nearest.push_back(std::sqrt(static_cast<double>(distance2[1])));  // [0] is the point itself
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int j = 1; j <= k; ++j) mean += cloud_mm[static_cast<std::size_t>(index[j])].getVector3fMap().cast<double>();
    mean /= k;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int j = 1; j <= k; ++j) {
      const Eigen::Vector3d d = cloud_mm[static_cast<std::size_t>(index[j])].getVector3fMap().cast<double>() - mean;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov, Eigen::EigenvaluesOnly);
    variance.push_back(std::max(solver.eigenvalues()[0], 0.0) / (k - 3));
  }
  if (nearest.empty()) return;
  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  spacing_mm = median(nearest);
  noise_mm = std::sqrt(median(variance) / kMedianChi2Over13);
}

/// Smoothed points with normals turned outward. A scanner over a floor sees faces that look up
/// (the top) or sideways (the walls): normals within 60 deg of the floor's normal are turned up,
/// the others away from the centre of their slab across the object's long axis (10 mm slabs),
/// which stays inside a sole even along its concave arch. Without a floor, away from the
/// centroid. (Away from the centroid fails for a sole twice over: its forefoot top lies below
/// the centroid, and along the arch the wall faces the centroid's side.)
CloudNormals::Ptr smooth_with_normals(const Cloud::Ptr& object, const Eigen::Vector3f& up,
                                     const solepath_scan_request& r) {
  auto tree = pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>);
  auto out = CloudNormals::Ptr(new CloudNormals);
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
  mls.setInputCloud(object);
  mls.setSearchMethod(tree);
  mls.setComputeNormals(true);
  // With no smoothing asked for, a degree-0 fit over a small radius estimates normals only.
  const double radius = r.smooth_mm > 0 ? r.smooth_mm : 3 * r.voxel_mm;
  mls.setPolynomialOrder(r.smooth_mm > 0 ? 2 : 0);
  mls.setSearchRadius(radius);
  mls.process(*out);
  if (r.smooth_mm <= 0) {  // keep the measured positions, only the normals are wanted
    for (std::size_t i = 0; i < out->size() && i < object->size(); ++i) {
      (*out)[i].getVector3fMap() = (*object)[i].getVector3fMap();
    }
  }
  Eigen::Vector4f centroid;
  pcl::compute3DCentroid(*out, centroid);
  const Eigen::Vector3f c = centroid.head<3>();
  // The long axis across up, and slab centres along it.
  Eigen::Vector3f axis = Eigen::Vector3f::UnitX();
  std::vector<Eigen::Vector3f> slab_sum;
  std::vector<float> slab_count;
  float axis_min = 0;
  constexpr float kSlab = 10;  // mm
  if (!up.isZero()) {
    Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
    for (const auto& p : out->points) {
      Eigen::Vector3f d = p.getVector3fMap() - c;
      d -= d.dot(up) * up;
      cov += d * d.transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> solver(cov);
    axis = solver.eigenvectors().col(2);
    axis_min = INFINITY;
    float axis_max = -INFINITY;
    for (const auto& p : out->points) {
      axis_min = std::min(axis_min, axis.dot(p.getVector3fMap()));
      axis_max = std::max(axis_max, axis.dot(p.getVector3fMap()));
    }
    const auto slabs = static_cast<std::size_t>((axis_max - axis_min) / kSlab) + 1;
    slab_sum.assign(std::min<std::size_t>(slabs, 100000), Eigen::Vector3f::Zero());
    slab_count.assign(slab_sum.size(), 0.f);
  }
  auto slab_of = [&](const Eigen::Vector3f& q) {
    const auto k = static_cast<std::size_t>(std::max(0.f, (axis.dot(q) - axis_min) / kSlab));
    return std::min(k, slab_sum.size() - 1);
  };
  for (const auto& p : out->points) {
    if (slab_sum.empty()) break;
    const std::size_t k = slab_of(p.getVector3fMap());
    slab_sum[k] += p.getVector3fMap();
    slab_count[k] += 1;
  }
  for (auto& p : out->points) {
    const Eigen::Vector3f n = p.getNormalVector3fMap();
    Eigen::Vector3f away = p.getVector3fMap() - c;
    if (!up.isZero()) {
      if (std::abs(n.dot(up)) > 0.5f) {
        away = up;
      } else {
        const std::size_t k = slab_of(p.getVector3fMap());
        away = p.getVector3fMap() - slab_sum[k] / slab_count[k];
        away -= away.dot(up) * up;
      }
    }
    if (n.dot(away) < 0) p.getNormalVector3fMap() *= -1;
  }
  return out;
}

/// A step's cloud to the caller's dumps (mm, back where the file put it), when it asked for them.
void send_cloud(solepath_scan_request& r, const char* name, const Cloud& cloud,
                const CloudNormals* normals, const Eigen::Vector3d& offset_mm) {
  if (!r.cloud) return;
  std::vector<double> xyz, n;
  xyz.reserve(3 * cloud.size());
  for (const auto& p : cloud.points) {
    xyz.insert(xyz.end(), {p.x + offset_mm.x(), p.y + offset_mm.y(), p.z + offset_mm.z()});
  }
  if (normals) {
    n.reserve(3 * normals->size());
    for (const auto& p : normals->points) n.insert(n.end(), {p.normal_x, p.normal_y, p.normal_z});
  }
  r.cloud(r.context, name, xyz.data(), normals ? n.data() : nullptr, cloud.size());
}

/// The mesh to the caller, back where the file put it (`offset_mm`: the cloud's origin in mm).
void deliver(const pcl::PolygonMesh& polygons, const Eigen::Vector3d& offset_mm,
             solepath_scan_request& r) {
  Cloud vertices;
  pcl::fromPCLPointCloud2(polygons.cloud, vertices);
  std::vector<double> xyz;
  xyz.reserve(3 * vertices.size());
  for (const auto& p : vertices) {
    xyz.insert(xyz.end(), {p.x + offset_mm.x(), p.y + offset_mm.y(), p.z + offset_mm.z()});
  }
  std::vector<std::int32_t> triangles;
  triangles.reserve(3 * polygons.polygons.size());
  for (const auto& polygon : polygons.polygons) {
    const auto& v = polygon.vertices;
    for (std::size_t j = 2; j < v.size(); ++j) {  // fans, should a polygon have more corners
      triangles.insert(triangles.end(), {static_cast<std::int32_t>(v[0]),
                                         static_cast<std::int32_t>(v[j - 1]),
                                         static_cast<std::int32_t>(v[j])});
    }
  }
  if (triangles.empty()) throw ScanFileError("no surface could be reconstructed from the scan");
  r.mesh(r.context, xyz.data(), vertices.size(), triangles.data(), triangles.size() / 3);
}

/// The scanner never sees the sole's bottom: it lies on the floor. Poisson needs a closed
/// boundary, so the footprint (the object's points projected onto the floor, on a grid of one
/// voxel, gaps of up to two cells closed) is filled with points on the floor plane whose normals
/// face down. The result is a closed solid with the flat bottom the sole really has.
std::size_t close_on_floor(CloudNormals& points, const Segmented& object, double cell_mm) {
  const Eigen::Vector3f n = object.up;
  const Eigen::Vector3f u = n.unitOrthogonal(), v = n.cross(u);
  Eigen::AlignedBox2f box;
  for (const auto& p : points.points) box.extend(Eigen::Vector2f(u.dot(p.getVector3fMap()), v.dot(p.getVector3fMap())));
  const auto cell = static_cast<float>(cell_mm);
  const int margin = 3;
  const int nx = static_cast<int>(box.sizes().x() / cell) + 2 * margin + 1;
  const int ny = static_cast<int>(box.sizes().y() / cell) + 2 * margin + 1;
  if (nx <= 0 || ny <= 0 || static_cast<double>(nx) * ny > 4e7) return 0;  // absurd grid: skip
  auto index = [&](int i, int j) { return static_cast<std::size_t>(j) * nx + i; };
  std::vector<char> seen(static_cast<std::size_t>(nx) * ny, 0);
  for (const auto& p : points.points) {
    const Eigen::Vector2f q(u.dot(p.getVector3fMap()), v.dot(p.getVector3fMap()));
    const int i = static_cast<int>((q.x() - box.min().x()) / cell) + margin;
    const int j = static_cast<int>((q.y() - box.min().y()) / cell) + margin;
    seen[index(i, j)] = 1;
  }
  // Closing (dilate, then erode) by two cells fills the gaps between projected points.
  auto morph = [&](const std::vector<char>& in, bool dilate) {
    std::vector<char> out(in.size(), 0);
    for (int j = 2; j < ny - 2; ++j) {
      for (int i = 2; i < nx - 2; ++i) {
        bool any = false, all = true;
        for (int dj = -2; dj <= 2; ++dj) {
          for (int di = -2; di <= 2; ++di) {
            const bool s = in[index(i + di, j + dj)] != 0;
            any = any || s;
            all = all && s;
          }
        }
        out[index(i, j)] = dilate ? any : all;
      }
    }
    return out;
  };
  const std::vector<char> footprint = morph(morph(seen, true), false);
  std::size_t added = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (!footprint[index(i, j)]) continue;
      const float a = box.min().x() + (static_cast<float>(i - margin) + 0.5f) * cell;
      const float b = box.min().y() + (static_cast<float>(j - margin) + 0.5f) * cell;
      pcl::PointNormal p;
      p.getVector3fMap() = a * u + b * v - object.floor_offset * n;
      p.getNormalVector3fMap() = -n;
      p.curvature = 0;
      points.push_back(p);
      ++added;
    }
  }
  return added;
}

pcl::PolygonMesh greedy_surface(const CloudNormals::Ptr& points, const solepath_scan_request& r) {
  auto tree = pcl::search::KdTree<pcl::PointNormal>::Ptr(new pcl::search::KdTree<pcl::PointNormal>);
  tree->setInputCloud(points);
  pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
  gp3.setSearchRadius(r.max_edge_mm);
  gp3.setMu(2.5);                         // neighbours within 2.5 x the local spacing
  gp3.setMaximumNearestNeighbors(100);
  gp3.setMaximumSurfaceAngle(M_PI / 4);   // do not connect across edges sharper than 45 deg
  gp3.setMinimumAngle(M_PI / 18);         // 10 deg
  gp3.setMaximumAngle(2 * M_PI / 3);      // 120 deg
  gp3.setNormalConsistency(true);         // normals were oriented outward above
  gp3.setConsistentVertexOrdering(true);
  gp3.setInputCloud(points);
  gp3.setSearchMethod(tree);
  pcl::PolygonMesh mesh;
  gp3.reconstruct(mesh);
  return mesh;
}

/// Poisson closes the surface everywhere, also where the scanner saw nothing (the sole's bottom
/// on the floor); triangles farther than two voxels from every measured point are trimmed.
pcl::PolygonMesh poisson_surface(const CloudNormals::Ptr& points, const solepath_scan_request& r,
                                 bool closed, std::size_t& trimmed) {
  pcl::Poisson<pcl::PointNormal> poisson;
  poisson.setDepth(r.poisson_depth);
  poisson.setInputCloud(points);
  pcl::PolygonMesh mesh;
  poisson.reconstruct(mesh);
  trimmed = 0;
  if (closed) return mesh;  // the data surround the object: nothing was invented
  Cloud vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  auto data = Cloud::Ptr(new Cloud);
  pcl::copyPointCloud(*points, *data);
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(data);
  std::vector<char> near(vertices.size(), 0);
  const double limit2 = 4 * r.voxel_mm * r.voxel_mm;
  std::vector<int> index(1);
  std::vector<float> distance2(1);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    near[i] = tree.nearestKSearch(vertices[i], 1, index, distance2) == 1 && distance2[0] <= limit2;
  }
  std::vector<pcl::Vertices> kept;
  for (const auto& polygon : mesh.polygons) {
    bool all = true;
    for (auto v : polygon.vertices) all = all && near[v];
    if (all) kept.push_back(polygon);
  }
  trimmed = mesh.polygons.size() - kept.size();
  mesh.polygons = std::move(kept);
  return mesh;
}


int reconstruct(solepath_scan_request& r) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // errors come back as text, not stderr
  auto warn = [&](const std::string& text) {
    if (r.warning) r.warning(r.context, text.c_str());
  };
  const std::vector<Eigen::Vector3d> read = read_points(r);
  r.points_read = read.size();
  if (read.empty()) throw ScanFileError("the scan has no points");
  Eigen::Vector3d origin;  // file units; the float cloud is relative to it
  std::size_t unusable = 0;
  Cloud::Ptr cloud = to_float_cloud(read, origin, unusable);
  r.points_unusable = unusable;
  if (unusable > 0) {
    warn(std::to_string(unusable) + " scan points dropped: coordinates not finite, or beyond " +
         number(kFarthestFromMedian) + " file units from the cloud's median");
  }
  if (cloud->size() < kMinPoints) {
    throw ScanFileError("only " + std::to_string(cloud->size()) + " usable points (of " +
                        std::to_string(read.size()) + " read); a scan of a sole has thousands");
  }

  if (r.outlier_k > 0) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
    sor.setInputCloud(cloud);
    sor.setMeanK(r.outlier_k);
    sor.setStddevMulThresh(r.outlier_std);
    auto kept = Cloud::Ptr(new Cloud);
    sor.filter(*kept);
    r.points_outliers = cloud->size() - kept->size();
    if (kept->size() < cloud->size()) {
      warn(std::to_string(cloud->size() - kept->size()) + " outlier points removed (of " +
           std::to_string(cloud->size()) + ")");
    }
    cloud = kept;
  }

  Segmented chosen;
  bool first_only_floor = false;
  int unit = -1;
  std::string sizes;
  for (std::size_t u = 0; u < r.unit_count && unit < 0; ++u) {
    Cloud scaled = *cloud;
    const auto s = static_cast<float>(r.unit_scales[u]);
    for (auto& p : scaled.points) p.getVector3fMap() *= s;
    Segmented candidate = segment(scaled, r);
    if (u == 0) first_only_floor = candidate.only_floor;
    const bool usable = candidate.object && candidate.object->size() >= kMinPoints;
    if (usable && candidate.size_mm >= r.min_size_mm && candidate.size_mm <= r.max_size_mm) {
      unit = static_cast<int>(u);
      chosen = std::move(candidate);
    } else {
      sizes += (sizes.empty() ? "" : ", ") + number(candidate.size_mm / s);
    }
  }
  if (unit < 0 && first_only_floor) {
    throw ScanFileError("the scan is a plane and nothing on it (" + std::to_string(cloud->size()) +
                        " points, fewer than " + std::to_string(kMinPoints) +
                        " of them off the floor plane)");
  }
  if (unit < 0) {
    throw ScanFileError("no unit explains the scanned object (largest cluster after removing the "
                        "floor measures " + sizes + " in file units; a sole is 100-400 mm in mm, "
                        "cm, m or in); set import.units");
  }
  r.unit_chosen = unit;
  r.size_found = chosen.size_mm;
  if (chosen.similar_clusters > 1) {
    throw ScanFileError(std::to_string(chosen.similar_clusters) + " objects of similar size in "
                        "the scan - two soles side by side? (the second has " +
                        std::to_string(100 * chosen.second_points / chosen.object->size()) +
                        " % of the largest's points); scan one sole at a time");
  }
  refuse_flat(*chosen.object, chosen.up.isZero(), r);
  r.points_voxels = chosen.voxel_points;
  r.points_floor = chosen.floor_points;
  r.points_strays = chosen.stray_points;
  r.points_other_clusters = chosen.other_points;
  {
    Cloud scaled = *cloud;
    const auto scale = static_cast<float>(r.unit_scales[unit]);
    for (auto& p : scaled.points) p.getVector3fMap() *= scale;
    estimate_spacing_and_noise(scaled, r.spacing_mm, r.noise_mm);
  }
  const Eigen::Vector3d offset_mm = origin * r.unit_scales[unit];
  send_cloud(r, "object", *chosen.object, nullptr, offset_mm);
  if (chosen.up.isZero()) {
    warn("scan: no floor plane found under the object; nothing removed as floor");
  } else {
    warn("scan: removed the floor plane (" + std::to_string(chosen.floor_points) + " points)");
  }
  if (chosen.stray_points > 0) {
    warn("scan: " + std::to_string(chosen.stray_points) + " stray points near the object removed");
  }
  if (chosen.other_clusters > 0) {
    warn("scan: kept the largest cluster, dropped " + std::to_string(chosen.other_clusters) +
         " others (" + std::to_string(chosen.other_points) + " points)");
  }
  r.points_kept = chosen.object->size();

  const CloudNormals::Ptr points = smooth_with_normals(chosen.object, chosen.up, r);
  if (points->size() < kMinPoints) throw ScanFileError("too few points left after smoothing");
  {
    Cloud positions;
    pcl::copyPointCloud(*points, positions);
    send_cloud(r, "cleaned", positions, points.get(), offset_mm);
  }
  if (r.surface == SOLEPATH_SCAN_POISSON) {
    const bool closed = !chosen.up.isZero();
    if (closed) {
      const std::size_t added = close_on_floor(*points, chosen, r.voxel_mm);
      warn("scan: closed the unseen bottom with " + std::to_string(added) +
           " points on the floor plane");
    }
    std::size_t trimmed = 0;
    const pcl::PolygonMesh mesh = poisson_surface(points, r, closed, trimmed);
    warn("scan: Poisson surface, " + std::to_string(trimmed) +
         " triangles away from the data trimmed");
    deliver(mesh, offset_mm, r);
  } else {
    deliver(greedy_surface(points, r), offset_mm, r);
  }
  return 0;
}

void set_error(solepath_scan_request& r, const char* text) {
  std::snprintf(r.error, sizeof r.error, "%s", text);
  for (char& c : r.error) {
    if (c == '\n') c = ' ';
  }
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int solepath_scan_reconstruct(
    solepath_scan_request* request) {
  if (!request) return 4;
  solepath_scan_request& r = *request;
  r.error[0] = '\0';
  if (r.abi != SOLEPATH_SCAN_ABI) {
    set_error(r, "libsolepath_scan was built for another version of solepath (ABI mismatch)");
    return 4;
  }
  if (!r.mesh || r.unit_count == 0 || !r.unit_scales) {
    set_error(r, "incomplete request");
    return 4;
  }
  try {
    return reconstruct(r);
  } catch (const ScanFileError& e) {
    set_error(r, e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    set_error(r, "out of memory");
    return 4;
  } catch (const std::exception& e) {
    set_error(r, e.what());
    return 4;
  }
}
