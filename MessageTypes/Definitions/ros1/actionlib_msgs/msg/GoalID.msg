time stamp

string id
