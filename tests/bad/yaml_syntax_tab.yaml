# the mistake: a tab indents a key; YAML indents with spaces only
choreography: yaml_syntax_tab
library: [library]
camera:
	location: [0, 1, -4]
	look_at: [0, 1, 0]
