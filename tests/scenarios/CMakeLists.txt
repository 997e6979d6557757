# tests of src/scenarios
