/PROG  PAPER_SOLE
/ATTR
OWNER		= MNEDITOR;
COMMENT		= "solepath";
PROG_SIZE	= 0;
FILE_NAME	= ;
VERSION		= 0;
LINE_COUNT	= 236;
MEMORY_SIZE	= 0;
PROTECT		= READ_WRITE;
TCD:  STACK_SIZE	= 0,
      TASK_PRIORITY	= 50,
      TIME_SLICE	= 0,
      BUSY_LAMP_OFF	= 0,
      ABORT_REQUEST	= 0,
      PAUSE_REQUEST	= 0;
DEFAULT_GROUP	= 1,*,*,*,*;
CONTROL_CODE	= 00000000 00000000;
/MN
   1:  !solepath 0.1.0: glue bead along ;
   2:  !the sole rim, Fanuc LS ;
   3:  !input: paper_sole.stl ;
   4:  !input sha256: ;
   5:  !f29767e35fc10b4b13eb79c7507e57a2 ;
   6:  !8f7dabddce2b755f425b58db24df2bbb ;
   7:  !config hash: ;
   8:  !3265b0307fa8720d4cc77e913cea06b7 ;
   9:  !4a0eabc61e316abbd14d785d41703365 ;
  10:  !robot: paper2014 (no vendor, ;
  11:  !parameters unverified) ;
  12:  !rows: 181 Cartesian moves, one ;
  13:  !per trajectory.csv row in order, ;
  14:  !process rows 17 to 163 ;
  15:  !poses: UF 1 = the sole (part) ;
  16:  !frame (mm, deg), set it before ;
  17:  !running: ;
  18:  !UF1 X 300.000 Y 0.000 ;
  19:  !UF1 Z 220.993 W 0.0000 ;
  20:  !UF1 P 0.0000 R 90.0000 ;
  21:  !tool: paper_gun (tool.preset), ;
  22:  !set by this program: it ;
  23:  !OVERWRITES UTOOL[9] ;
  24:  !(export.fanuc_utool) through ;
  25:  !PR[99] ;
  26:  !(export.fanuc_tool_register) ;
  27:  !with the TCP in the flange ;
  28:  !frame: ;
  29:  !UT9 X 0.000 Y 0.000 ;
  30:  !UT9 Z 0.000 W 0.0000 ;
  31:  !UT9 P 0.0000 R 0.0000 ;
  32:  !payload: 1.000 kg at 0.0 0.0 ;
  33:  !-97.5 mm (flange frame), TP ;
  34:  !cannot set a payload schedules ;
  35:  !values: enter them and select it ;
  36:  !P[1] = start joints, P[n+2] = ;
  37:  !trajectory row n, CONFIG from ;
  38:  !the IK branch ;
  39:  !speed = chord / time step in ;
  40:  !whole mm/sec, CNT = 100 x blend ;
  41:  !/ half the shorter move ;
  42:  !gun DO[1] via TB ;
  43:  PR[99]=LPOS ;
  44:  PR[99,1]=0.000 ;
  45:  PR[99,2]=0.000 ;
  46:  PR[99,3]=0.000 ;
  47:  PR[99,4]=0.0000 ;
  48:  PR[99,5]=0.0000 ;
  49:  PR[99,6]=0.0000 ;
  50:  UTOOL[9]=PR[99] ;
  51:  UFRAME_NUM=1 ;
  52:  UTOOL_NUM=9 ;
  53:  DO[1]=OFF ;
  54:J P[1] 10% FINE    ;
  55:L P[2] 50mm/sec FINE    ;
  56:L P[3] 50mm/sec CNT50    ;
  57:L P[4] 4mm/sec CNT50    ;
  58:L P[5] 13mm/sec CNT50    ;
  59:L P[6] 18mm/sec CNT50    ;
  60:L P[7] 22mm/sec CNT50    ;
  61:L P[8] 25mm/sec CNT50    ;
  62:L P[9] 28mm/sec CNT50    ;
  63:L P[10] 30mm/sec CNT50    ;
  64:L P[11] 32mm/sec CNT50    ;
  65:L P[12] 34mm/sec CNT50    ;
  66:L P[13] 36mm/sec CNT50    ;
  67:L P[14] 37mm/sec CNT50    ;
  68:L P[15] 38mm/sec CNT50    ;
  69:L P[16] 39mm/sec CNT50    ;
  70:L P[17] 39mm/sec CNT50    ;
  71:L P[18] 40mm/sec CNT50    ;
  72:L P[19] 40mm/sec CNT50 TB 0.00sec,DO[1]=ON    ;
  73:L P[20] 40mm/sec CNT50    ;
  74:L P[21] 40mm/sec CNT50    ;
  75:L P[22] 40mm/sec CNT50    ;
  76:L P[23] 40mm/sec CNT50    ;
  77:L P[24] 40mm/sec CNT50    ;
  78:L P[25] 40mm/sec CNT50    ;
  79:L P[26] 40mm/sec CNT50    ;
  80:L P[27] 40mm/sec CNT50    ;
  81:L P[28] 40mm/sec CNT50    ;
  82:L P[29] 40mm/sec CNT50    ;
  83:L P[30] 40mm/sec CNT50    ;
  84:L P[31] 40mm/sec CNT50    ;
  85:L P[32] 40mm/sec CNT50    ;
  86:L P[33] 40mm/sec CNT50    ;
  87:L P[34] 40mm/sec CNT50    ;
  88:L P[35] 40mm/sec CNT50    ;
  89:L P[36] 40mm/sec CNT50    ;
  90:L P[37] 40mm/sec CNT50    ;
  91:L P[38] 40mm/sec CNT50    ;
  92:L P[39] 40mm/sec CNT50    ;
  93:L P[40] 40mm/sec CNT50    ;
  94:L P[41] 40mm/sec CNT50    ;
  95:L P[42] 40mm/sec CNT50    ;
  96:L P[43] 40mm/sec CNT50    ;
  97:L P[44] 40mm/sec CNT50    ;
  98:L P[45] 40mm/sec CNT50    ;
  99:L P[46] 40mm/sec CNT50    ;
 100:L P[47] 40mm/sec CNT50    ;
 101:L P[48] 40mm/sec CNT50    ;
 102:L P[49] 40mm/sec CNT50    ;
 103:L P[50] 40mm/sec CNT50    ;
 104:L P[51] 40mm/sec CNT50    ;
 105:L P[52] 40mm/sec CNT50    ;
 106:L P[53] 40mm/sec CNT50    ;
 107:L P[54] 40mm/sec CNT50    ;
 108:L P[55] 40mm/sec CNT50    ;
 109:L P[56] 40mm/sec CNT50    ;
 110:L P[57] 40mm/sec CNT50    ;
 111:L P[58] 40mm/sec CNT50    ;
 112:L P[59] 40mm/sec CNT50    ;
 113:L P[60] 40mm/sec CNT50    ;
 114:L P[61] 40mm/sec CNT50    ;
 115:L P[62] 40mm/sec CNT50    ;
 116:L P[63] 40mm/sec CNT50    ;
 117:L P[64] 40mm/sec CNT50    ;
 118:L P[65] 40mm/sec CNT50    ;
 119:L P[66] 40mm/sec CNT50    ;
 120:L P[67] 40mm/sec CNT50    ;
 121:L P[68] 40mm/sec CNT50    ;
 122:L P[69] 40mm/sec CNT50    ;
 123:L P[70] 40mm/sec CNT50    ;
 124:L P[71] 40mm/sec CNT50    ;
 125:L P[72] 40mm/sec CNT50    ;
 126:L P[73] 40mm/sec CNT50    ;
 127:L P[74] 40mm/sec CNT50    ;
 128:L P[75] 40mm/sec CNT50    ;
 129:L P[76] 40mm/sec CNT50    ;
 130:L P[77] 40mm/sec CNT50    ;
 131:L P[78] 40mm/sec CNT50    ;
 132:L P[79] 40mm/sec CNT50    ;
 133:L P[80] 40mm/sec CNT50    ;
 134:L P[81] 40mm/sec CNT50    ;
 135:L P[82] 40mm/sec CNT50    ;
 136:L P[83] 40mm/sec CNT50    ;
 137:L P[84] 40mm/sec CNT50    ;
 138:L P[85] 40mm/sec CNT50    ;
 139:L P[86] 40mm/sec CNT50    ;
 140:L P[87] 40mm/sec CNT50    ;
 141:L P[88] 40mm/sec CNT50    ;
 142:L P[89] 40mm/sec CNT50    ;
 143:L P[90] 40mm/sec CNT50    ;
 144:L P[91] 40mm/sec CNT50    ;
 145:L P[92] 40mm/sec CNT50    ;
 146:L P[93] 40mm/sec CNT50    ;
 147:L P[94] 40mm/sec CNT50    ;
 148:L P[95] 40mm/sec CNT50    ;
 149:L P[96] 40mm/sec CNT50    ;
 150:L P[97] 40mm/sec CNT50    ;
 151:L P[98] 40mm/sec CNT50    ;
 152:L P[99] 40mm/sec CNT50    ;
 153:L P[100] 40mm/sec CNT50    ;
 154:L P[101] 40mm/sec CNT50    ;
 155:L P[102] 40mm/sec CNT50    ;
 156:L P[103] 40mm/sec CNT50    ;
 157:L P[104] 40mm/sec CNT50    ;
 158:L P[105] 40mm/sec CNT50    ;
 159:L P[106] 40mm/sec CNT50    ;
 160:L P[107] 40mm/sec CNT50    ;
 161:L P[108] 40mm/sec CNT50    ;
 162:L P[109] 40mm/sec CNT50    ;
 163:L P[110] 40mm/sec CNT50    ;
 164:L P[111] 40mm/sec CNT50    ;
 165:L P[112] 40mm/sec CNT50    ;
 166:L P[113] 40mm/sec CNT50    ;
 167:L P[114] 40mm/sec CNT50    ;
 168:L P[115] 40mm/sec CNT50    ;
 169:L P[116] 40mm/sec CNT50    ;
 170:L P[117] 40mm/sec CNT50    ;
 171:L P[118] 40mm/sec CNT50    ;
 172:L P[119] 40mm/sec CNT50    ;
 173:L P[120] 40mm/sec CNT50    ;
 174:L P[121] 40mm/sec CNT50    ;
 175:L P[122] 40mm/sec CNT50    ;
 176:L P[123] 40mm/sec CNT50    ;
 177:L P[124] 40mm/sec CNT50    ;
 178:L P[125] 40mm/sec CNT50    ;
 179:L P[126] 40mm/sec CNT50    ;
 180:L P[127] 40mm/sec CNT50    ;
 181:L P[128] 40mm/sec CNT50    ;
 182:L P[129] 40mm/sec CNT50    ;
 183:L P[130] 40mm/sec CNT50    ;
 184:L P[131] 40mm/sec CNT50    ;
 185:L P[132] 40mm/sec CNT50    ;
 186:L P[133] 40mm/sec CNT50    ;
 187:L P[134] 40mm/sec CNT50    ;
 188:L P[135] 40mm/sec CNT50    ;
 189:L P[136] 40mm/sec CNT50    ;
 190:L P[137] 40mm/sec CNT50    ;
 191:L P[138] 40mm/sec CNT50    ;
 192:L P[139] 40mm/sec CNT50    ;
 193:L P[140] 40mm/sec CNT50    ;
 194:L P[141] 40mm/sec CNT50    ;
 195:L P[142] 40mm/sec CNT50    ;
 196:L P[143] 40mm/sec CNT50    ;
 197:L P[144] 40mm/sec CNT50    ;
 198:L P[145] 40mm/sec CNT50    ;
 199:L P[146] 40mm/sec CNT50    ;
 200:L P[147] 40mm/sec CNT50    ;
 201:L P[148] 40mm/sec CNT50    ;
 202:L P[149] 40mm/sec CNT50    ;
 203:L P[150] 40mm/sec CNT50    ;
 204:L P[151] 40mm/sec CNT50    ;
 205:L P[152] 40mm/sec CNT50    ;
 206:L P[153] 40mm/sec CNT50    ;
 207:L P[154] 40mm/sec CNT50    ;
 208:L P[155] 40mm/sec CNT50    ;
 209:L P[156] 40mm/sec CNT50    ;
 210:L P[157] 40mm/sec CNT50    ;
 211:L P[158] 40mm/sec CNT50    ;
 212:L P[159] 40mm/sec CNT50    ;
 213:L P[160] 40mm/sec CNT50    ;
 214:L P[161] 40mm/sec CNT50    ;
 215:L P[162] 40mm/sec CNT50    ;
 216:L P[163] 40mm/sec CNT50    ;
 217:L P[164] 40mm/sec CNT50    ;
 218:L P[165] 40mm/sec CNT50 TB 0.00sec,DO[1]=OFF    ;
 219:L P[166] 40mm/sec CNT50    ;
 220:L P[167] 40mm/sec CNT50    ;
 221:L P[168] 39mm/sec CNT50    ;
 222:L P[169] 39mm/sec CNT50    ;
 223:L P[170] 38mm/sec CNT50    ;
 224:L P[171] 37mm/sec CNT50    ;
 225:L P[172] 36mm/sec CNT50    ;
 226:L P[173] 34mm/sec CNT50    ;
 227:L P[174] 32mm/sec CNT50    ;
 228:L P[175] 30mm/sec CNT50    ;
 229:L P[176] 28mm/sec CNT50    ;
 230:L P[177] 25mm/sec CNT50    ;
 231:L P[178] 22mm/sec CNT50    ;
 232:L P[179] 18mm/sec CNT50    ;
 233:L P[180] 13mm/sec CNT50    ;
 234:L P[181] 4mm/sec CNT50    ;
 235:L P[182] 50mm/sec FINE    ;
 236:  DO[1]=OFF ;
/POS
P[1]{
   GP1:
	UF : 1, UT : 9,
	J1=  -15.7955 deg,	J2=  -27.3723 deg,	J3=   59.1261 deg,
	J4=    0.1056 deg,	J5=   55.7523 deg,	J6=   74.1595 deg
};
P[2]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -79.090  mm,	Y =    19.327  mm,	Z =    29.270  mm,
	W =  177.5763 deg,	P =    0.5941 deg,	R =   -0.0251 deg
};
P[3]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -79.401  mm,	Y =    18.058  mm,	Z =    -0.702  mm,
	W =  177.5763 deg,	P =    0.5941 deg,	R =   -0.0251 deg
};
P[4]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -83.066  mm,	Y =    19.620  mm,	Z =    -0.734  mm,
	W =  177.5227 deg,	P =    0.4740 deg,	R =   -0.0205 deg
};
P[5]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -86.754  mm,	Y =    21.127  mm,	Z =    -0.773  mm,
	W =  177.4879 deg,	P =    0.3759 deg,	R =   -0.0165 deg
};
P[6]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -90.488  mm,	Y =    22.516  mm,	Z =    -0.813  mm,
	W =  177.4709 deg,	P =    0.2957 deg,	R =   -0.0131 deg
};
P[7]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -94.290  mm,	Y =    23.704  mm,	Z =    -0.848  mm,
	W =  177.4679 deg,	P =    0.2303 deg,	R =   -0.0102 deg
};
P[8]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -98.180  mm,	Y =    24.566  mm,	Z =    -0.872  mm,
	W =  177.4700 deg,	P =    0.1782 deg,	R =   -0.0079 deg
};
P[9]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -102.148  mm,	Y =    24.924  mm,	Z =    -0.877  mm,
	W =  177.4713 deg,	P =    0.1387 deg,	R =   -0.0061 deg
};
P[10]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -106.115  mm,	Y =    24.556  mm,	Z =    -0.852  mm,
	W =  177.4697 deg,	P =    0.1084 deg,	R =   -0.0048 deg
};
P[11]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -109.878  mm,	Y =    23.250  mm,	Z =    -0.788  mm,
	W =  177.4690 deg,	P =    0.0864 deg,	R =   -0.0038 deg
};
P[12]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -113.216  mm,	Y =    21.078  mm,	Z =    -0.688  mm,
	W =  177.4894 deg,	P =    0.0702 deg,	R =   -0.0031 deg
};
P[13]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -116.059  mm,	Y =    18.290  mm,	Z =    -0.564  mm,
	W =  177.5727 deg,	P =    0.0590 deg,	R =   -0.0025 deg
};
P[14]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -118.416  mm,	Y =    15.080  mm,	Z =    -0.430  mm,
	W =  177.7429 deg,	P =    0.0498 deg,	R =   -0.0020 deg
};
P[15]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -120.362  mm,	Y =    11.606  mm,	Z =    -0.298  mm,
	W =  178.0079 deg,	P =    0.0417 deg,	R =   -0.0015 deg
};
P[16]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -121.928  mm,	Y =     7.945  mm,	Z =    -0.181  mm,
	W =  178.3687 deg,	P =    0.0377 deg,	R =   -0.0011 deg
};
P[17]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -123.118  mm,	Y =     4.144  mm,	Z =    -0.087  mm,
	W =  178.8144 deg,	P =    0.0380 deg,	R =   -0.0008 deg
};
P[18]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -123.901  mm,	Y =     0.238  mm,	Z =    -0.025  mm,
	W =  179.3680 deg,	P =    0.0365 deg,	R =   -0.0004 deg
};
P[19]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -124.202  mm,	Y =    -3.734  mm,	Z =    -0.003  mm,
	W =  179.9822 deg,	P =    0.0408 deg,	R =    0.0000 deg
};
P[20]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -123.862  mm,	Y =    -7.704  mm,	Z =    -0.023  mm,
	W = -179.4186 deg,	P =    0.0375 deg,	R =    0.0004 deg
};
P[21]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -122.740  mm,	Y =   -11.526  mm,	Z =    -0.082  mm,
	W = -178.8680 deg,	P =    0.0297 deg,	R =    0.0006 deg
};
P[22]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -120.777  mm,	Y =   -14.992  mm,	Z =    -0.165  mm,
	W = -178.4188 deg,	P =    0.0391 deg,	R =    0.0011 deg
};
P[23]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -118.108  mm,	Y =   -17.948  mm,	Z =    -0.257  mm,
	W = -178.1052 deg,	P =    0.0472 deg,	R =    0.0016 deg
};
P[24]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -114.992  mm,	Y =   -20.429  mm,	Z =    -0.346  mm,
	W = -177.8948 deg,	P =    0.0631 deg,	R =    0.0023 deg
};
P[25]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -111.592  mm,	Y =   -22.505  mm,	Z =    -0.429  mm,
	W = -177.7464 deg,	P =    0.0807 deg,	R =    0.0032 deg
};
P[26]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -108.011  mm,	Y =   -24.248  mm,	Z =    -0.505  mm,
	W = -177.6445 deg,	P =    0.0982 deg,	R =    0.0040 deg
};
P[27]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -104.307  mm,	Y =   -25.715  mm,	Z =    -0.573  mm,
	W = -177.5809 deg,	P =    0.1183 deg,	R =    0.0050 deg
};
P[28]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -100.521  mm,	Y =   -26.953  mm,	Z =    -0.635  mm,
	W = -177.5340 deg,	P =    0.1523 deg,	R =    0.0066 deg
};
P[29]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -96.677  mm,	Y =   -27.997  mm,	Z =    -0.692  mm,
	W = -177.5054 deg,	P =    0.1972 deg,	R =    0.0086 deg
};
P[30]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -92.793  mm,	Y =   -28.882  mm,	Z =    -0.746  mm,
	W = -177.4876 deg,	P =    0.2539 deg,	R =    0.0111 deg
};
P[31]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -88.881  mm,	Y =   -29.635  mm,	Z =    -0.799  mm,
	W = -177.4773 deg,	P =    0.3244 deg,	R =    0.0143 deg
};
P[32]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -84.950  mm,	Y =   -30.283  mm,	Z =    -0.853  mm,
	W = -177.4725 deg,	P =    0.4142 deg,	R =    0.0183 deg
};
P[33]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -81.007  mm,	Y =   -30.848  mm,	Z =    -0.911  mm,
	W = -177.4706 deg,	P =    0.5322 deg,	R =    0.0235 deg
};
P[34]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -77.055  mm,	Y =   -31.352  mm,	Z =    -0.975  mm,
	W = -177.4698 deg,	P =    0.6855 deg,	R =    0.0303 deg
};
P[35]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -73.099  mm,	Y =   -31.810  mm,	Z =    -1.049  mm,
	W = -177.4670 deg,	P =    0.8783 deg,	R =    0.0389 deg
};
P[36]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -69.139  mm,	Y =   -32.244  mm,	Z =    -1.137  mm,
	W = -177.4635 deg,	P =    1.1216 deg,	R =    0.0497 deg
};
P[37]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -65.179  mm,	Y =   -32.667  mm,	Z =    -1.244  mm,
	W = -177.4653 deg,	P =    1.4313 deg,	R =    0.0634 deg
};
P[38]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -61.220  mm,	Y =   -33.087  mm,	Z =    -1.374  mm,
	W = -177.4723 deg,	P =    1.8107 deg,	R =    0.0799 deg
};
P[39]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -57.262  mm,	Y =   -33.516  mm,	Z =    -1.533  mm,
	W = -177.4872 deg,	P =    2.2667 deg,	R =    0.0994 deg
};
P[40]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -53.307  mm,	Y =   -33.958  mm,	Z =    -1.728  mm,
	W = -177.5020 deg,	P =    2.8209 deg,	R =    0.1230 deg
};
P[41]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -49.358  mm,	Y =   -34.426  mm,	Z =    -1.967  mm,
	W = -177.5193 deg,	P =    3.4983 deg,	R =    0.1515 deg
};
P[42]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -45.416  mm,	Y =   -34.920  mm,	Z =    -2.258  mm,
	W = -177.5307 deg,	P =    4.2952 deg,	R =    0.1851 deg
};
P[43]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -41.481  mm,	Y =   -35.437  mm,	Z =    -2.607  mm,
	W = -177.5281 deg,	P =    5.1955 deg,	R =    0.2240 deg
};
P[44]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -37.557  mm,	Y =   -35.985  mm,	Z =    -3.024  mm,
	W = -177.5167 deg,	P =    6.2006 deg,	R =    0.2684 deg
};
P[45]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -33.644  mm,	Y =   -36.557  mm,	Z =    -3.512  mm,
	W = -177.5179 deg,	P =    7.2732 deg,	R =    0.3144 deg
};
P[46]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -29.746  mm,	Y =   -37.155  mm,	Z =    -4.072  mm,
	W = -177.5410 deg,	P =    8.3107 deg,	R =    0.3556 deg
};
P[47]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -25.860  mm,	Y =   -37.772  mm,	Z =    -4.700  mm,
	W = -177.5734 deg,	P =    9.2503 deg,	R =    0.3903 deg
};
P[48]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -21.986  mm,	Y =   -38.398  mm,	Z =    -5.387  mm,
	W = -177.5997 deg,	P =   10.0429 deg,	R =    0.4188 deg
};
P[49]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -18.122  mm,	Y =   -39.036  mm,	Z =    -6.121  mm,
	W = -177.6125 deg,	P =   10.6321 deg,	R =    0.4408 deg
};
P[50]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -14.265  mm,	Y =   -39.674  mm,	Z =    -6.884  mm,
	W = -177.6245 deg,	P =   10.9087 deg,	R =    0.4498 deg
};
P[51]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -10.408  mm,	Y =   -40.308  mm,	Z =    -7.654  mm,
	W = -177.6647 deg,	P =   10.8553 deg,	R =    0.4400 deg
};
P[52]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    -6.546  mm,	Y =   -40.930  mm,	Z =    -8.409  mm,
	W = -177.7099 deg,	P =   10.4853 deg,	R =    0.4170 deg
};
P[53]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    -2.674  mm,	Y =   -41.535  mm,	Z =    -9.129  mm,
	W = -177.7416 deg,	P =    9.8380 deg,	R =    0.3861 deg
};
P[54]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =     1.211  mm,	Y =   -42.108  mm,	Z =    -9.797  mm,
	W = -177.7752 deg,	P =    8.9706 deg,	R =    0.3471 deg
};
P[55]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =     5.113  mm,	Y =   -42.642  mm,	Z =   -10.400  mm,
	W = -177.7950 deg,	P =    7.9919 deg,	R =    0.3067 deg
};
P[56]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =     9.032  mm,	Y =   -43.127  mm,	Z =   -10.932  mm,
	W = -177.8225 deg,	P =    6.9345 deg,	R =    0.2630 deg
};
P[57]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    12.966  mm,	Y =   -43.552  mm,	Z =   -11.391  mm,
	W = -177.8720 deg,	P =    5.8947 deg,	R =    0.2186 deg
};
P[58]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    16.915  mm,	Y =   -43.907  mm,	Z =   -11.777  mm,
	W = -177.9044 deg,	P =    4.9015 deg,	R =    0.1791 deg
};
P[59]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    20.877  mm,	Y =   -44.181  mm,	Z =   -12.095  mm,
	W = -177.9301 deg,	P =    4.0090 deg,	R =    0.1448 deg
};
P[60]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    24.849  mm,	Y =   -44.366  mm,	Z =   -12.354  mm,
	W = -177.9392 deg,	P =    3.2338 deg,	R =    0.1163 deg
};
P[61]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    28.826  mm,	Y =   -44.453  mm,	Z =   -12.559  mm,
	W = -177.9372 deg,	P =    2.5912 deg,	R =    0.0933 deg
};
P[62]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    32.807  mm,	Y =   -44.434  mm,	Z =   -12.719  mm,
	W = -177.9405 deg,	P =    2.0413 deg,	R =    0.0734 deg
};
P[63]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    36.787  mm,	Y =   -44.303  mm,	Z =   -12.840  mm,
	W = -177.9282 deg,	P =    1.5722 deg,	R =    0.0569 deg
};
P[64]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    40.763  mm,	Y =   -44.058  mm,	Z =   -12.925  mm,
	W = -177.9087 deg,	P =    1.1639 deg,	R =    0.0425 deg
};
P[65]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    44.730  mm,	Y =   -43.696  mm,	Z =   -12.980  mm,
	W = -177.8924 deg,	P =    0.7973 deg,	R =    0.0293 deg
};
P[66]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    48.685  mm,	Y =   -43.217  mm,	Z =   -13.006  mm,
	W = -177.8663 deg,	P =    0.4540 deg,	R =    0.0169 deg
};
P[67]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    52.624  mm,	Y =   -42.622  mm,	Z =   -13.004  mm,
	W = -177.8345 deg,	P =    0.1088 deg,	R =    0.0041 deg
};
P[68]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    56.544  mm,	Y =   -41.913  mm,	Z =   -12.972  mm,
	W = -177.8008 deg,	P =   -0.2565 deg,	R =   -0.0099 deg
};
P[69]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    60.443  mm,	Y =   -41.097  mm,	Z =   -12.910  mm,
	W = -177.7561 deg,	P =   -0.6597 deg,	R =   -0.0258 deg
};
P[70]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    64.319  mm,	Y =   -40.179  mm,	Z =   -12.813  mm,
	W = -177.7094 deg,	P =   -1.1290 deg,	R =   -0.0452 deg
};
P[71]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    68.169  mm,	Y =   -39.163  mm,	Z =   -12.678  mm,
	W = -177.6527 deg,	P =   -1.6760 deg,	R =   -0.0687 deg
};
P[72]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    71.992  mm,	Y =   -38.056  mm,	Z =   -12.500  mm,
	W = -177.5997 deg,	P =   -2.3002 deg,	R =   -0.0964 deg
};
P[73]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    75.786  mm,	Y =   -36.861  mm,	Z =   -12.273  mm,
	W = -177.5617 deg,	P =   -3.0228 deg,	R =   -0.1287 deg
};
P[74]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    79.549  mm,	Y =   -35.584  mm,	Z =   -11.993  mm,
	W = -177.5340 deg,	P =   -3.8240 deg,	R =   -0.1646 deg
};
P[75]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    83.279  mm,	Y =   -34.226  mm,	Z =   -11.657  mm,
	W = -177.5117 deg,	P =   -4.6776 deg,	R =   -0.2030 deg
};
P[76]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    86.973  mm,	Y =   -32.785  mm,	Z =   -11.263  mm,
	W = -177.4670 deg,	P =   -5.5728 deg,	R =   -0.2461 deg
};
P[77]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    90.625  mm,	Y =   -31.259  mm,	Z =   -10.810  mm,
	W = -177.4285 deg,	P =   -6.4946 deg,	R =   -0.2911 deg
};
P[78]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    94.229  mm,	Y =   -29.640  mm,	Z =   -10.298  mm,
	W = -177.4366 deg,	P =   -7.4214 deg,	R =   -0.3313 deg
};
P[79]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    97.774  mm,	Y =   -27.914  mm,	Z =    -9.729  mm,
	W = -177.4790 deg,	P =   -8.3902 deg,	R =   -0.3681 deg
};
P[80]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   101.246  mm,	Y =   -26.062  mm,	Z =    -9.106  mm,
	W = -177.5436 deg,	P =   -9.3559 deg,	R =   -0.3996 deg
};
P[81]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   104.625  mm,	Y =   -24.060  mm,	Z =    -8.436  mm,
	W = -177.6430 deg,	P =  -10.2739 deg,	R =   -0.4206 deg
};
P[82]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   107.881  mm,	Y =   -21.876  mm,	Z =    -7.732  mm,
	W = -177.7509 deg,	P =  -11.1704 deg,	R =   -0.4359 deg
};
P[83]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   110.977  mm,	Y =   -19.475  mm,	Z =    -7.007  mm,
	W = -177.9149 deg,	P =  -12.0084 deg,	R =   -0.4340 deg
};
P[84]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   113.861  mm,	Y =   -16.825  mm,	Z =    -6.279  mm,
	W = -178.1536 deg,	P =  -12.8492 deg,	R =   -0.4108 deg
};
P[85]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   116.479  mm,	Y =   -13.904  mm,	Z =    -5.584  mm,
	W = -178.5588 deg,	P =  -13.5321 deg,	R =   -0.3373 deg
};
P[86]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   118.776  mm,	Y =   -10.710  mm,	Z =    -4.951  mm,
	W = -179.0231 deg,	P =  -14.1353 deg,	R =   -0.2386 deg
};
P[87]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   120.705  mm,	Y =    -7.267  mm,	Z =    -4.410  mm,
	W = -179.5149 deg,	P =  -14.6629 deg,	R =   -0.1228 deg
};
P[88]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   122.233  mm,	Y =    -3.612  mm,	Z =    -3.989  mm,
	W =  179.9517 deg,	P =  -15.0883 deg,	R =    0.0126 deg
};
P[89]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   123.341  mm,	Y =     0.205  mm,	Z =    -3.709  mm,
	W =  179.3867 deg,	P =  -15.3822 deg,	R =    0.1627 deg
};
P[90]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   124.009  mm,	Y =     4.131  mm,	Z =    -3.585  mm,
	W =  178.8052 deg,	P =  -15.5478 deg,	R =    0.3203 deg
};
P[91]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   124.197  mm,	Y =     8.110  mm,	Z =    -3.630  mm,
	W =  178.3034 deg,	P =  -15.5830 deg,	R =    0.4559 deg
};
P[92]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   123.868  mm,	Y =    12.074  mm,	Z =    -3.850  mm,
	W =  177.8952 deg,	P =  -15.5006 deg,	R =    0.5627 deg
};
P[93]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   122.972  mm,	Y =    15.936  mm,	Z =    -4.246  mm,
	W =  177.5948 deg,	P =  -15.2570 deg,	R =    0.6333 deg
};
P[94]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   121.466  mm,	Y =    19.582  mm,	Z =    -4.805  mm,
	W =  177.4404 deg,	P =  -14.8486 deg,	R =    0.6563 deg
};
P[95]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   119.352  mm,	Y =    22.886  mm,	Z =    -5.499  mm,
	W =  177.4123 deg,	P =  -14.2673 deg,	R =    0.6381 deg
};
P[96]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   116.737  mm,	Y =    25.789  mm,	Z =    -6.276  mm,
	W =  177.4573 deg,	P =  -13.5560 deg,	R =    0.5964 deg
};
P[97]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   113.775  mm,	Y =    28.330  mm,	Z =    -7.081  mm,
	W =  177.5014 deg,	P =  -12.7841 deg,	R =    0.5532 deg
};
P[98]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   110.583  mm,	Y =    30.578  mm,	Z =    -7.875  mm,
	W =  177.5409 deg,	P =  -11.9514 deg,	R =    0.5095 deg
};
P[99]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   107.237  mm,	Y =    32.601  mm,	Z =    -8.638  mm,
	W =  177.6293 deg,	P =  -11.0176 deg,	R =    0.4533 deg
};
P[100]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   103.781  mm,	Y =    34.448  mm,	Z =    -9.355  mm,
	W =  177.7421 deg,	P =  -10.0588 deg,	R =    0.3946 deg
};
P[101]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   100.240  mm,	Y =    36.150  mm,	Z =   -10.016  mm,
	W =  177.9047 deg,	P =   -9.0770 deg,	R =    0.3307 deg
};
P[102]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    96.629  mm,	Y =    37.722  mm,	Z =   -10.618  mm,
	W =  177.9974 deg,	P =   -8.0802 deg,	R =    0.2816 deg
};
P[103]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    92.955  mm,	Y =    39.166  mm,	Z =   -11.157  mm,
	W =  178.0717 deg,	P =   -7.0738 deg,	R =    0.2376 deg
};
P[104]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    89.222  mm,	Y =    40.473  mm,	Z =   -11.633  mm,
	W =  178.1503 deg,	P =   -6.1200 deg,	R =    0.1973 deg
};
P[105]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    85.432  mm,	Y =    41.631  mm,	Z =   -12.045  mm,
	W =  178.2309 deg,	P =   -5.2014 deg,	R =    0.1604 deg
};
P[106]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    81.588  mm,	Y =    42.620  mm,	Z =   -12.393  mm,
	W =  178.3070 deg,	P =   -4.3027 deg,	R =    0.1271 deg
};
P[107]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    77.696  mm,	Y =    43.417  mm,	Z =   -12.678  mm,
	W =  178.3554 deg,	P =   -3.4291 deg,	R =    0.0984 deg
};
P[108]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    73.761  mm,	Y =    44.002  mm,	Z =   -12.903  mm,
	W =  178.3926 deg,	P =   -2.6393 deg,	R =    0.0740 deg
};
P[109]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    69.796  mm,	Y =    44.352  mm,	Z =   -13.070  mm,
	W =  178.4289 deg,	P =   -1.9315 deg,	R =    0.0530 deg
};
P[110]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    65.815  mm,	Y =    44.453  mm,	Z =   -13.186  mm,
	W =  178.4425 deg,	P =   -1.3228 deg,	R =    0.0360 deg
};
P[111]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    61.835  mm,	Y =    44.298  mm,	Z =   -13.256  mm,
	W =  178.4390 deg,	P =   -0.8091 deg,	R =    0.0221 deg
};
P[112]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    57.872  mm,	Y =    43.887  mm,	Z =   -13.286  mm,
	W =  178.4146 deg,	P =   -0.3808 deg,	R =    0.0105 deg
};
P[113]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    53.943  mm,	Y =    43.230  mm,	Z =   -13.280  mm,
	W =  178.3615 deg,	P =   -0.0019 deg,	R =    0.0001 deg
};
P[114]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    50.059  mm,	Y =    42.344  mm,	Z =   -13.242  mm,
	W =  178.2985 deg,	P =    0.3466 deg,	R =   -0.0103 deg
};
P[115]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    46.228  mm,	Y =    41.252  mm,	Z =   -13.176  mm,
	W =  178.2219 deg,	P =    0.6785 deg,	R =   -0.0211 deg
};
P[116]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    42.454  mm,	Y =    39.979  mm,	Z =   -13.080  mm,
	W =  178.1342 deg,	P =    1.0095 deg,	R =   -0.0329 deg
};
P[117]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    38.737  mm,	Y =    38.549  mm,	Z =   -12.956  mm,
	W =  178.0435 deg,	P =    1.3704 deg,	R =   -0.0468 deg
};
P[118]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    35.075  mm,	Y =    36.989  mm,	Z =   -12.801  mm,
	W =  177.9455 deg,	P =    1.7725 deg,	R =   -0.0636 deg
};
P[119]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    31.462  mm,	Y =    35.320  mm,	Z =   -12.615  mm,
	W =  177.8415 deg,	P =    2.2202 deg,	R =   -0.0837 deg
};
P[120]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    27.892  mm,	Y =    33.566  mm,	Z =   -12.393  mm,
	W =  177.7464 deg,	P =    2.7251 deg,	R =   -0.1072 deg
};
P[121]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    24.358  mm,	Y =    31.745  mm,	Z =   -12.133  mm,
	W =  177.6638 deg,	P =    3.3206 deg,	R =   -0.1354 deg
};
P[122]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    20.852  mm,	Y =    29.877  mm,	Z =   -11.830  mm,
	W =  177.5977 deg,	P =    4.0218 deg,	R =   -0.1686 deg
};
P[123]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    17.367  mm,	Y =    27.978  mm,	Z =   -11.480  mm,
	W =  177.5449 deg,	P =    4.7972 deg,	R =   -0.2054 deg
};
P[124]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    13.893  mm,	Y =    26.070  mm,	Z =   -11.080  mm,
	W =  177.4720 deg,	P =    5.6437 deg,	R =   -0.2488 deg
};
P[125]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    10.425  mm,	Y =    24.163  mm,	Z =   -10.625  mm,
	W =  177.4230 deg,	P =    6.5540 deg,	R =   -0.2943 deg
};
P[126]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =     6.952  mm,	Y =    22.278  mm,	Z =   -10.114  mm,
	W =  177.4233 deg,	P =    7.4961 deg,	R =   -0.3364 deg
};
P[127]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =     3.472  mm,	Y =    20.424  mm,	Z =    -9.545  mm,
	W =  177.4935 deg,	P =    8.4109 deg,	R =   -0.3669 deg
};
P[128]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    -0.027  mm,	Y =    18.624  mm,	Z =    -8.922  mm,
	W =  177.5560 deg,	P =    9.2510 deg,	R =   -0.3931 deg
};
P[129]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    -3.552  mm,	Y =    16.894  mm,	Z =    -8.248  mm,
	W =  177.6047 deg,	P =    9.9971 deg,	R =   -0.4161 deg
};
P[130]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =    -7.111  mm,	Y =    15.252  mm,	Z =    -7.534  mm,
	W =  177.6818 deg,	P =   10.5562 deg,	R =   -0.4249 deg
};
P[131]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -10.709  mm,	Y =    13.711  mm,	Z =    -6.790  mm,
	W =  177.7889 deg,	P =   10.8741 deg,	R =   -0.4173 deg
};
P[132]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -14.353  mm,	Y =    12.291  mm,	Z =    -6.034  mm,
	W =  177.9071 deg,	P =   10.9059 deg,	R =   -0.3961 deg
};
P[133]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -18.051  mm,	Y =    11.012  mm,	Z =    -5.283  mm,
	W =  178.0229 deg,	P =   10.6272 deg,	R =   -0.3648 deg
};
P[134]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -21.807  mm,	Y =     9.901  mm,	Z =    -4.556  mm,
	W =  178.1269 deg,	P =   10.1003 deg,	R =   -0.3286 deg
};
P[135]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -25.621  mm,	Y =     8.971  mm,	Z =    -3.873  mm,
	W =  178.2147 deg,	P =    9.3616 deg,	R =   -0.2905 deg
};
P[136]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -29.486  mm,	Y =     8.239  mm,	Z =    -3.248  mm,
	W =  178.3042 deg,	P =    8.4155 deg,	R =   -0.2483 deg
};
P[137]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -33.399  mm,	Y =     7.735  mm,	Z =    -2.692  mm,
	W =  178.3692 deg,	P =    7.3365 deg,	R =   -0.2083 deg
};
P[138]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -37.346  mm,	Y =     7.473  mm,	Z =    -2.214  mm,
	W =  178.4086 deg,	P =    6.2449 deg,	R =   -0.1732 deg
};
P[139]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -41.310  mm,	Y =     7.451  mm,	Z =    -1.814  mm,
	W =  178.4255 deg,	P =    5.2260 deg,	R =   -0.1434 deg
};
P[140]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -45.274  mm,	Y =     7.671  mm,	Z =    -1.488  mm,
	W =  178.4086 deg,	P =    4.3158 deg,	R =   -0.1198 deg
};
P[141]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -49.221  mm,	Y =     8.147  mm,	Z =    -1.230  mm,
	W =  178.3489 deg,	P =    3.5466 deg,	R =   -0.1022 deg
};
P[142]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -53.138  mm,	Y =     8.847  mm,	Z =    -1.031  mm,
	W =  178.2663 deg,	P =    2.8780 deg,	R =   -0.0871 deg
};
P[143]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -57.015  mm,	Y =     9.751  mm,	Z =    -0.885  mm,
	W =  178.1606 deg,	P =    2.3132 deg,	R =   -0.0743 deg
};
P[144]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -60.847  mm,	Y =    10.839  mm,	Z =    -0.782  mm,
	W =  178.0553 deg,	P =    1.8428 deg,	R =   -0.0626 deg
};
P[145]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -64.628  mm,	Y =    12.091  mm,	Z =    -0.716  mm,
	W =  177.9458 deg,	P =    1.4641 deg,	R =   -0.0525 deg
};
P[146]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -68.366  mm,	Y =    13.470  mm,	Z =    -0.681  mm,
	W =  177.8394 deg,	P =    1.1614 deg,	R =   -0.0438 deg
};
P[147]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -72.066  mm,	Y =    14.946  mm,	Z =    -0.670  mm,
	W =  177.7391 deg,	P =    0.9245 deg,	R =   -0.0365 deg
};
P[148]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -75.740  mm,	Y =    16.487  mm,	Z =    -0.679  mm,
	W =  177.6507 deg,	P =    0.7389 deg,	R =   -0.0303 deg
};
P[149]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -79.401  mm,	Y =    18.058  mm,	Z =    -0.702  mm,
	W =  177.5763 deg,	P =    0.5941 deg,	R =   -0.0251 deg
};
P[150]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -83.066  mm,	Y =    19.620  mm,	Z =    -0.734  mm,
	W =  177.5227 deg,	P =    0.4740 deg,	R =   -0.0205 deg
};
P[151]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -86.754  mm,	Y =    21.127  mm,	Z =    -0.773  mm,
	W =  177.4879 deg,	P =    0.3759 deg,	R =   -0.0165 deg
};
P[152]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -90.488  mm,	Y =    22.516  mm,	Z =    -0.813  mm,
	W =  177.4709 deg,	P =    0.2957 deg,	R =   -0.0131 deg
};
P[153]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -94.290  mm,	Y =    23.704  mm,	Z =    -0.848  mm,
	W =  177.4679 deg,	P =    0.2303 deg,	R =   -0.0102 deg
};
P[154]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -98.180  mm,	Y =    24.566  mm,	Z =    -0.872  mm,
	W =  177.4700 deg,	P =    0.1782 deg,	R =   -0.0079 deg
};
P[155]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -102.148  mm,	Y =    24.924  mm,	Z =    -0.877  mm,
	W =  177.4713 deg,	P =    0.1387 deg,	R =   -0.0061 deg
};
P[156]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -106.115  mm,	Y =    24.556  mm,	Z =    -0.852  mm,
	W =  177.4697 deg,	P =    0.1084 deg,	R =   -0.0048 deg
};
P[157]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -109.878  mm,	Y =    23.250  mm,	Z =    -0.788  mm,
	W =  177.4690 deg,	P =    0.0864 deg,	R =   -0.0038 deg
};
P[158]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -113.216  mm,	Y =    21.078  mm,	Z =    -0.688  mm,
	W =  177.4894 deg,	P =    0.0702 deg,	R =   -0.0031 deg
};
P[159]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -116.059  mm,	Y =    18.290  mm,	Z =    -0.564  mm,
	W =  177.5727 deg,	P =    0.0590 deg,	R =   -0.0025 deg
};
P[160]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -118.416  mm,	Y =    15.080  mm,	Z =    -0.430  mm,
	W =  177.7429 deg,	P =    0.0498 deg,	R =   -0.0020 deg
};
P[161]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -120.362  mm,	Y =    11.606  mm,	Z =    -0.298  mm,
	W =  178.0079 deg,	P =    0.0417 deg,	R =   -0.0015 deg
};
P[162]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -121.928  mm,	Y =     7.945  mm,	Z =    -0.181  mm,
	W =  178.3687 deg,	P =    0.0377 deg,	R =   -0.0011 deg
};
P[163]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -123.118  mm,	Y =     4.144  mm,	Z =    -0.087  mm,
	W =  178.8144 deg,	P =    0.0380 deg,	R =   -0.0008 deg
};
P[164]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -123.901  mm,	Y =     0.238  mm,	Z =    -0.025  mm,
	W =  179.3680 deg,	P =    0.0365 deg,	R =   -0.0004 deg
};
P[165]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -124.202  mm,	Y =    -3.734  mm,	Z =    -0.003  mm,
	W =  179.9822 deg,	P =    0.0408 deg,	R =    0.0000 deg
};
P[166]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -123.862  mm,	Y =    -7.704  mm,	Z =    -0.023  mm,
	W = -179.4186 deg,	P =    0.0375 deg,	R =    0.0004 deg
};
P[167]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -122.740  mm,	Y =   -11.526  mm,	Z =    -0.082  mm,
	W = -178.8680 deg,	P =    0.0297 deg,	R =    0.0006 deg
};
P[168]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -120.777  mm,	Y =   -14.992  mm,	Z =    -0.165  mm,
	W = -178.4188 deg,	P =    0.0391 deg,	R =    0.0011 deg
};
P[169]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -118.108  mm,	Y =   -17.948  mm,	Z =    -0.257  mm,
	W = -178.1052 deg,	P =    0.0472 deg,	R =    0.0016 deg
};
P[170]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -114.992  mm,	Y =   -20.429  mm,	Z =    -0.346  mm,
	W = -177.8948 deg,	P =    0.0631 deg,	R =    0.0023 deg
};
P[171]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -111.592  mm,	Y =   -22.505  mm,	Z =    -0.429  mm,
	W = -177.7464 deg,	P =    0.0807 deg,	R =    0.0032 deg
};
P[172]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -108.011  mm,	Y =   -24.248  mm,	Z =    -0.505  mm,
	W = -177.6445 deg,	P =    0.0982 deg,	R =    0.0040 deg
};
P[173]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -104.307  mm,	Y =   -25.715  mm,	Z =    -0.573  mm,
	W = -177.5809 deg,	P =    0.1183 deg,	R =    0.0050 deg
};
P[174]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =  -100.521  mm,	Y =   -26.953  mm,	Z =    -0.635  mm,
	W = -177.5340 deg,	P =    0.1523 deg,	R =    0.0066 deg
};
P[175]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -96.677  mm,	Y =   -27.997  mm,	Z =    -0.692  mm,
	W = -177.5054 deg,	P =    0.1972 deg,	R =    0.0086 deg
};
P[176]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -92.793  mm,	Y =   -28.882  mm,	Z =    -0.746  mm,
	W = -177.4876 deg,	P =    0.2539 deg,	R =    0.0111 deg
};
P[177]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -88.881  mm,	Y =   -29.635  mm,	Z =    -0.799  mm,
	W = -177.4773 deg,	P =    0.3244 deg,	R =    0.0143 deg
};
P[178]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -84.950  mm,	Y =   -30.283  mm,	Z =    -0.853  mm,
	W = -177.4725 deg,	P =    0.4142 deg,	R =    0.0183 deg
};
P[179]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -81.007  mm,	Y =   -30.848  mm,	Z =    -0.911  mm,
	W = -177.4706 deg,	P =    0.5322 deg,	R =    0.0235 deg
};
P[180]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -77.055  mm,	Y =   -31.352  mm,	Z =    -0.975  mm,
	W = -177.4698 deg,	P =    0.6855 deg,	R =    0.0303 deg
};
P[181]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -73.099  mm,	Y =   -31.810  mm,	Z =    -1.049  mm,
	W = -177.4670 deg,	P =    0.8783 deg,	R =    0.0389 deg
};
P[182]{
   GP1:
	UF : 1, UT : 9,		CONFIG : 'N U T, 0, 0, 0',
	X =   -72.638  mm,	Y =   -33.135  mm,	Z =    28.918  mm,
	W = -177.4670 deg,	P =    0.8783 deg,	R =    0.0389 deg
};
/END
