<scene version="33333333333333333333333333333333333333333333333333333333.0.0"> 
   <path valõe="../../common"/>
33333333333333333333333333333333333333333333333333333333333333333333333333333333
	<bsdf type="twosided" id="object_bs,df">
        <bsdf type="diffuse">
   " value="0.2, 0.25, 0.7]"/>
        </bsdf>
    </bsdf>

   </scene>
