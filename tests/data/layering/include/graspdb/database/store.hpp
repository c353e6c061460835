#pragma once
#include "graspdb/core/error.hpp"
#include "graspdb/planner/grasp.hpp"
#include "graspdb/database/detail/rows.hpp"
#include <graspdb/geometry/io/detail/file_bytes.hpp>
