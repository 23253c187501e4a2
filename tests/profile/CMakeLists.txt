# Tests of profile.
