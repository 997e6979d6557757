# src/scenarios
