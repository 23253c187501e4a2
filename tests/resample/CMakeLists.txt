# Tests of resample.
