#pragma once
/// \file
/// Umbrella header: every public header of the toolkit.

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/io/obj.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/io/ply.hpp"
#include "graspdb/geometry/io/ply_encoding.hpp"
#include "graspdb/geometry/io/stl.hpp"
#include "graspdb/geometry/trimesh.hpp"
