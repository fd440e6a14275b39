#pragma once
/// \file
/// Everything a game needs: include this one header and link ressort::engine.

#include "ressort/energy.hpp"
#include "ressort/integrator.hpp"
#include "ressort/model.hpp"
#include "ressort/stability.hpp"
#include "ressort/state.hpp"
#include "ressort/step_status.hpp"
#include "ressort/world.hpp"
