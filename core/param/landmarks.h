#pragma once
// Topology on blue-noise landmarks (the default route of parameterize): the fair Morse
// function, its saddles and the separatrix loops of paper §3.3 are computed on a Poisson-disk subsample of the
// cloud, then the loops are carried over to every point and the cuts, the periodic harmonic forms of eq. (1)
// and the integer-period checks are made on the full cloud with its own operators.
//
// Why: the index of a critical point and the maximum principle of the umbrella function need a sampling
// without large holes or clumps. An i.i.d. random sample has both (its gaps and clusters give the harmonic
// function spurious extrema), noise adds them too, while a Poisson-disk subset at a few local spacings is
// near-uniform whatever the input sampling was. The landmark set is also small: at 200,000 points the Morse
// function and the tracing run on a few thousand points, and only the forms (which the map needs anyway) are
// solved on the full cloud, sharing its factorization with the map.
//
// A loop is a polyline on the landmarks' MLS surface; it is projected onto the full cloud's MLS surface and
// its cut there is the edge-crossing cut of homology.h. A handle narrower than a few landmark spacings is
// not seen; the checks on the full cloud catch loops that do not carry over (periods off the integers).
#include <cstddef>
#include <cstdint>

#include "core/param/homology.h"

namespace ps::param {

struct LandmarkOptions {
  // Poisson-disk radius in units of the local spacing, taken as the 90th percentile over the cloud of the
  // distance to the 6th nearest neighbour (the sparsest tenth of a graded or random sampling sets it). 0.5 is
  // about the spacing of a blue-noise sample of that density: it thins the clumps of an i.i.d. sample and
  // leaves a blue-noise one nearly whole. Measured on 4,000-point i.i.d. tori: 1 and 2 (700 and 300 landmarks)
  // lose the handle's saddles on some seeds; 0.5 (1,900 landmarks) and 0.7 (1,200) find them on all.
  double radius = 0.35;
  // Upper bound on the landmark count (the radius grows to keep it); 0: none.
  std::size_t max_points = 8000;
  // Clouds smaller than this use every point as a landmark (no subsample).
  std::size_t min_points = 1000;
  std::uint64_t seed = 1;
};

// The indices of the landmarks (sorted), every point when the cloud is below options.min_points.
std::vector<int> landmark_indices(const pointcloud::Cloud& cloud, const LandmarkOptions& options = {});

// The homology basis of `cloud` with loops found on its landmarks (see the header), forms and checks on
// `cloud` with `laplacian` and `gradient`. Genus 0 gives no loops. Throws ps::Error like homology_basis(), and
// when the landmarks' own rims (where the tracing stops) are not as many as the cloud's.
HomologyBasis landmark_homology(const pointcloud::Cloud& cloud, const Laplacian& laplacian,
                                const GradientOperator& gradient, const HomologyOptions& homology = {},
                                const LandmarkOptions& options = {});

// The genus found on the landmarks with the Morse function (fair_morse_function), the cloud's boundary loops
// carried over to them (their points' nearest landmarks) rather than detected again.
MorseFunction landmark_morse(const pointcloud::Cloud& cloud, const MorseOptions& morse = {},
                             const LandmarkOptions& options = {});

}  // namespace ps::param
