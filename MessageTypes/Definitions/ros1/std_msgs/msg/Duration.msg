duration data
