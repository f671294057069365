// A deliberate violation for the layering test: geometry (level 1) must not see the encoder.
#pragma once
#include "codec/core/status.h"
#include "codec/encoder.h"
