# header-only: registry.hpp
