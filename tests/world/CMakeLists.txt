# tests of src/world
