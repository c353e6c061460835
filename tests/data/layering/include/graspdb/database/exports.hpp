#pragma once
#include "graspdb/core/types.hpp"
#include "graspdb/exchange/moveit.hpp"
