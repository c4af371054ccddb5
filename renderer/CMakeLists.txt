# renderer: in progress
