# forager smc: statistical model checking of missions (docs/smc.md): the
# queries, Wald's test and the estimates over seeds, and the cross-entropy
# importance sampler over a space (falsify's proposal model).
add_library(forager_smc STATIC query.cpp sequential.cpp rare_event.cpp missions.cpp)
target_include_directories(forager_smc PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(forager_smc PUBLIC forager_stats forager_falsify forager_sim PRIVATE forager_warnings)
