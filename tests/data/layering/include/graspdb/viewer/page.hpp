#pragma once
#include "graspdb/core/types.hpp"
