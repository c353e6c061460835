#pragma once
#include "graspdb/quality/epsilon.hpp"
#include "graspdb/testing/hand_battery.hpp"
