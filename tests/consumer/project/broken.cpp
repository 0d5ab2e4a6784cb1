// Never compiled: the build stops when `nile compile` rejects specs/broken.nile.
#include <nile_specs/broken.hpp>

int main() {
    const nile_specs::broken sampler{nile::image{1, 1}};
    return static_cast<int>(sampler.spp());
}
