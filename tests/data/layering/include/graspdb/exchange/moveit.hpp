#pragma once
#include "graspdb/database/records.hpp"
#include "graspdb/planner/grasp.hpp"
