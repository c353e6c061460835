#pragma once
#include "graspdb/database/records.hpp"
#include "graspdb/shape/detail/moments.hpp"
