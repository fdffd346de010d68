cmake_minimum_required(VERSION 3.16)
project(wrong_plugin LANGUAGES C)

find_package(Warpbench REQUIRED)
warpbench_add_plugin(wrong wrong.c) # -> wrong.so
