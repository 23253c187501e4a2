# Client tools.
