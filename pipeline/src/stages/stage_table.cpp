#include "stage.hpp"

namespace solepath::pipeline {

const std::array<const Stage*, 9>& stage_table() {
  static const std::array<const Stage*, 9> table{
      &import_stage(),     &orient_stage(),   &extract_rim_stage(),
      &resample_stage(),   &frames_stage(),   &ik_stage(),
      &trajectory_stage(), &simulate_stage(), &export_stage()};
  return table;
}

}  // namespace solepath::pipeline
