# The lab (issue 3) lands here.
