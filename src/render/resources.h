// SPDX-License-Identifier: MIT
// Internal: files embedded into the binary at build time (shaders/, data/colormaps/) by
// src/render/embed_resources.cmake, so the tool does not depend on its working directory.
#pragma once

#include <string_view>

namespace auvplan::render::detail {

/// The contents of an embedded file by its path relative to the repository root
/// ("shaders/mesh.frag", "data/colormaps/deep.csv"); empty when there is no such file.
std::string_view embedded_resource(std::string_view path);

}  // namespace auvplan::render::detail
