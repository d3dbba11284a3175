// a stray include
