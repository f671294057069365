// A deliberate violation for the layering test: codec/ never includes GL.
#pragma once
#include <GL/gl.h>
