// Everything the output stage writes, for a program that wants it all; a file that
// needs one part includes that part's header.
#pragma once

#include "laneplan/cover_output.hpp"
#include "laneplan/picture.hpp"
#include "laneplan/plan_output.hpp"
#include "laneplan/potential_picture.hpp"
