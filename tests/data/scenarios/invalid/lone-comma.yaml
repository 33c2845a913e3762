# a token that cannot start a node (yaml-cpp 0.7 LoadAll loops forever on it)
,
