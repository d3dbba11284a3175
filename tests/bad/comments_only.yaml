# the mistake: a file of comments only
# (nothing else)
