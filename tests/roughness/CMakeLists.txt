# Tests of roughness.
