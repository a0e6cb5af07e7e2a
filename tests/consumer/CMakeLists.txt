# A separate project that uses the installed qsddre package (find_package),
# defines its own finite-horizon Riccati solver through the public interface,
# and registers it. Built and run by the consumer_package CTest test.
cmake_minimum_required(VERSION 3.25)
project(qsddre_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(qsddre 0.1 REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE qsddre::solvers)
