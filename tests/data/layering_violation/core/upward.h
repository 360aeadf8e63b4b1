// A ground header that includes the pipeline: check_layers.py must reject it.
#pragma once
#include "bench/pipeline/pipeline.h"
