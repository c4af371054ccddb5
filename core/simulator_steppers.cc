// engine implementation in progress
