# A program outside the blocksim tree that uses the installed library: it builds the paper's
# Fig. 4 experiment in C++ and adds a block of its own.
cmake_minimum_required(VERSION 3.25)
project(blocksim_embed LANGUAGES CXX)

find_package(blocksim REQUIRED)

add_executable(fig4_embed fig4_embed.cc)
target_compile_features(fig4_embed PRIVATE cxx_std_20)
target_link_libraries(fig4_embed PRIVATE blocksim::blocks)
