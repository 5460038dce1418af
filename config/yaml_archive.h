#pragma once
/// @file
/// The YAML archives moved to controllers/yaml_archive.h, beside the laws whose gains they read;
/// this header only forwards there for the layers that still include it here.

#include "controllers/yaml_archive.h"
