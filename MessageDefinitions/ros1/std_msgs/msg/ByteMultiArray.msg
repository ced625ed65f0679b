MultiArrayLayout  layout
byte[]            data
