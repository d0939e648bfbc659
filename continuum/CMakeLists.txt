# The deal.II continuum solver (mu(I) chute and hopper flows) is built here by the continuum issue;
# deal.II is already located by the top-level CMakeLists.txt so that configuration fails early
# when it is missing.
