# a list, not a mapping
- region
- start
