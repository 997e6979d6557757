# src/apps
