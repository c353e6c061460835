#pragma once
#include "graspdb/database/store.hpp"
#include "graspdb/core/values.hpp"
#include "graspdb/hand/detail/advance.hpp"
#include "graspdb/testing/hand_battery.hpp"
