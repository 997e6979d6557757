# src/world
