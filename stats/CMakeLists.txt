# Binomial statistics and Wald's sequential test (forager smc, forager report):
# pure computation over counts, Boost.Math's distributions beneath.
add_library(forager_stats STATIC binomial.cpp sprt.cpp)
target_include_directories(forager_stats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forager_stats PUBLIC Boost::headers PRIVATE forager_warnings)
