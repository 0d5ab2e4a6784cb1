// The umbrella header (DESIGN §7): everything a renderer needs to write nile::sampler<spec> and use
// its samples. The run-time loader, nile::load, lives in <nile/load.hpp> (library nile::runtime).
#pragma once

#include "nile/element/value.hpp"
#include "nile/pixel/image.hpp"
#include "nile/sampler/sampler.hpp"
