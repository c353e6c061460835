#pragma once
#include "graspdb/planner/grasp.hpp"
#include "graspdb/graspdb.hpp"
