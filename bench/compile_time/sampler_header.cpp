// The baseline of scripts/measure-compile-time: the typed sampler's header and nothing else.
#include "nile/sampler/sampler.hpp"
