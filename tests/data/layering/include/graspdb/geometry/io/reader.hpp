#pragma once
#include "graspdb/geometry/io/detail/file_bytes.hpp"
#include "graspdb/geometry/detail/mesh_build.hpp"
#include "detail/file_bytes.hpp"
