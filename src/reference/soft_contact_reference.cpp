// placeholder: being written (issue 2/4)
