#pragma once
/// \file
/// Everything a game needs: include this one header and link ressort::engine.

#include "ressort/body_def.hpp"
#include "ressort/checkpoint.hpp"
#include "ressort/collider.hpp"
#include "ressort/definition.hpp"
#include "ressort/energy.hpp"
#include "ressort/guard.hpp"
#include "ressort/handles.hpp"
#include "ressort/integrator.hpp"
#include "ressort/model.hpp"
#include "ressort/stability.hpp"
#include "ressort/state.hpp"
#include "ressort/step_status.hpp"
#include "ressort/wind.hpp"
#include "ressort/world.hpp"
#include "ressort/world_settings.hpp"
