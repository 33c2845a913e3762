// SPDX-License-Identifier: MIT
// The only way GL enters the project: libOSMesa exports the GL 4.5 core entry points, so the
// prototypes are used directly (no loader). Never link libGL beside it (NOTES-platform.md).
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>  // includes GL/gl.h, which glext.h needs first

#include <GL/glext.h>
