// An unknown primitive in a body read item by item.
x = 1;
View "bad" {
  SP(0,0,0){x};
  SX(0,0,0){x};
};
// expect error line 5: Unknown element type 'SX'
