// SPDX-License-Identifier: MIT
#pragma once

#include "core/geo.h"
#include "terrain/bathymetry_source.h"
#include "terrain/terrain.h"

namespace auvplan::terrain {

/// The synthetic seabed of `source` over the frame's region, as an elevation grid in the frame's
/// planning coordinates: `resolution` nodes along each side spanning the region's rectangle
/// (LocalFrame::region_rect()), plus one node of margin beyond each edge. In fractions (u, v) ∈ [0,
/// 1]² of the region,
///
///   z(u, v) = −base_depth_m + roughness_m · N(u, v) + Σ_features ± h · 2^(−(d / w)²)
///
/// N is value noise in [−1, 1]: four octaves of 4, 8, 16 and 32 lattice cells across the region,
/// amplitudes 1, ½, ¼, ⅛ (normalised by their sum), lattice values uniform in [−1, 1) from
/// Rng(derive_seed(seed, 0)), quintic fade between them (C2), periodic beyond the region. Features
/// (see SyntheticFeature) add (seamount, ridge) or cut (canyon) a Gaussian of half-width w in true
/// metres; the random seamounts come after the explicit features, from Rng(derive_seed(seed, 1)):
/// centre uniform in [0.1, 0.9]², height uniform in [0.2, 0.6)·base_depth_m, width in [0.03, 0.08).
/// Separate streams keep the noise unchanged when seamounts are added. Deterministic: the same
/// source and frame give the same grid bit for bit. Throws std::invalid_argument (validate()).
ElevationGrid synthetic_grid(const SyntheticSource& source, const LocalFrame& frame);

}  // namespace auvplan::terrain
