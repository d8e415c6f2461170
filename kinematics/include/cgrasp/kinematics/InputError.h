// Transitional: InputError lives in cgrasp/common/InputError.h.
#pragma once
#include "cgrasp/common/InputError.h"
