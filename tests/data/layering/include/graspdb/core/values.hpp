#pragma once
#include <vector>
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/trimesh.hpp"
  #  include <graspdb/shape/zernike.hpp>
