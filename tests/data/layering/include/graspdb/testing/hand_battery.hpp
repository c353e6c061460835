#pragma once
#include <gtest/gtest.h>
#include "graspdb/database/records.hpp"
#include "graspdb/hand/autograsp.hpp"
#include "graspdb/testing/autograsp_stepped.hpp"
#include "graspdb/hand/detail/advance.hpp"
