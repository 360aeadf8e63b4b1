// A formulation that reaches into the front end: check_layers.py must reject it.
#pragma once
#include "frontends/corridor/box_inflation.h"
