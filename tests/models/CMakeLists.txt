# model tests: added with the plant
