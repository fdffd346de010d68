cmake_minimum_required(VERSION 3.16)
project(my_lambert LANGUAGES C)

find_package(Warpbench REQUIRED)
warpbench_add_plugin(my_lambert my_lambert.c) # -> my_lambert.so
