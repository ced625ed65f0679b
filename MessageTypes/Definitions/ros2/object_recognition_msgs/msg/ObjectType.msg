string key

string db
