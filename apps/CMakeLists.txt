# apps: in progress
