# the mistake: the file is a list, not a mapping
- choreography: not_a_mapping
- library: [library]
