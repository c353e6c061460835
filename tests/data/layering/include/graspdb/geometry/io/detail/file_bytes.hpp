#pragma once
#include <cstdio>
#include "graspdb/core/error.hpp"
