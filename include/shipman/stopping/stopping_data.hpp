#pragma once
/// The crash stop's plain data (StoppingData and its parts). They are part of a ship's data
/// (ShipData::stopping), so they are declared in the model layer,
/// shipman/model/stopping_data.hpp; this header keeps them available under the stopping
/// layer's name, which depends on the model and not the other way.

#include "shipman/model/stopping_data.hpp"
