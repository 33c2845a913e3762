# a key indented less than its siblings
region:
    lon_min_deg: 111
  lon_max_deg: 113
