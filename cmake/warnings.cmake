# Warnings for forager's own targets (third-party headers come from /usr/include
# and are treated as system headers).
add_library(forager_warnings INTERFACE)
target_compile_options(forager_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# Boost.MSM's headers are deprecated-include heavy; these silence notes, not our code.
target_compile_definitions(forager_warnings INTERFACE BOOST_ALLOW_DEPRECATED_HEADERS BOOST_BIND_GLOBAL_PLACEHOLDERS)
