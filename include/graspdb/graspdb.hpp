#pragma once
/// \file
/// Umbrella header: every public header of the toolkit.

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/trimesh.hpp"
