string key

string value
