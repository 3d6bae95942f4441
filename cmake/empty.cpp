// Placeholder translation unit for a library that is header-only so far.
